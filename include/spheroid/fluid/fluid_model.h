#ifndef spheroid_fluid_fluid_model_h
#define spheroid_fluid_fluid_model_h

#include <deal.II/base/function.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/distributed/solution_transfer.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/lac/trilinos_vector.h>

#include <spheroid/core/physics_model.h>
#include <spheroid/core/simulation_context.h>
#include <spheroid/fluid/flow_measures.h>
#include <spheroid/fluid/fluid_law.h>
#include <spheroid/fluid/fluid_solver_parameters.h>
#include <spheroid/fluid/level_set.h>
#include <spheroid/fluid/scalar_space.h>
#include <spheroid/fluid/stokes_problem.h>
#include <spheroid/fluid/transported_fields.h>

#include <memory>
#include <string>

namespace Spheroid
{
  namespace Fluid
  {
    /**
     * The Eulerian viscoelastic fluid with a free surface (FluidLaw) on a
     * fixed box around the sample.
     *
     * Unknowns: velocity and pressure (Q2-P1disc, or Taylor-Hood Q2-Q1) of
     * creeping flow;
     * on one Q1 space the level set phi (sample where phi < 0) and the
     * components of the elastic tensors A1 and B.  A step from t_n to
     * t_n+1:
     *   1. Stokes for the velocity of t_n+1 with the stress linearised about
     *      the tensors of t_n (FluidLaw::stress_predictor), the ambient
     *      Newtonian medium outside, and the plates: on the sample's surface
     *      (the zero level set, cut-cell quadrature) the solid's unilateral
     *      penalty law (push, never pull; frictionless or sticking), iterated
     *      to a fixed active set; in the plate regions a penalty forcing that
     *      keeps the ambient medium from flowing through the plates;
     *   2. transport of phi, A1, B with that velocity (Crank-Nicolson, SUPG);
     *   3. the tensors' local update at the nodes (FluidLaw::updated_tensors)
     *      with the sample's velocity gradient lumped to each node;
     *   4. a constant shift of phi that restores the sample volume, and phi
     *      reinitialised to a signed distance away from the surface;
     *   5. the tensors continued outside the sample from its surface;
     * then, with Interface refinement, the mesh follows the surface.
     * See doc/fluid-model.md.
     */
    template <int dim>
    class FluidModel : public PhysicsModel<dim>
    {
    public:
      FluidModel(const SimulationContext<dim> &context,
                 dealii::ParameterHandler     &prm);

      static void
      declare_parameters(dealii::ParameterHandler &prm);

      void
      create_mesh(const bool refine) override;
      void
      setup() override;
      StepStatus
      solve_time_step(const double t_old, const double t_new) override;
      void
      accept_time_step() override;
      void
      reject_time_step() override;
      void
      add_statistics(IO::StatisticsTable &statistics) override;
      void
      write_fields(const double t) override;
      void
      attach_checkpoint_data() override;
      std::string
      detach_checkpoint_data() override;
      void
      resume(const std::string &rank_state) override;

      /// For verification of the level set alone (after setup()): moves
      /// the sample over a step of length @p dt with the velocity field
      /// @p velocity instead of the flow's, then corrects its volume and
      /// reinitialises phi as a step does; the tensors are left alone.
      void
      move_sample(const dealii::Function<dim> &velocity, const double dt);
      /// The sample's volume (axisymmetric: of the whole sample).
      double
      sample_volume() const;
      /// Largest |d| over the zero level set (its cut-cell quadrature
      /// points), with d the signed distance @p exact to the true surface.
      double
      surface_error(const dealii::Function<dim> &exact) const;
      /// Largest |phi - d| over the level-set DoFs where |d| < @p band.
      double
      level_set_error(const dealii::Function<dim> &exact,
                      const double                 band) const;

      /// For verification of the refinement along the surface (all ranks).
      struct SurfaceBand
      {
        unsigned int n_cells;      ///< active cells of the mesh
        unsigned int n_coarse_cut; ///< cut cells coarser than the finest
      };
      SurfaceBand
      surface_band() const;

    private:
      using Vector       = dealii::TrilinosWrappers::MPI::Vector;
      using ScalarFields = TransportedFields<dim>;
      static constexpr unsigned int n_tensor_components =
        ScalarFields::n_tensor_components;

      /// Sets the flow, the scalar fields and the cell size up on the
      /// current mesh.
      void
      setup_spaces();
      /// The level set of the initial sample, the tensors at rest.
      void
      initialise_fields();
      /// What the Stokes problem of the step ending at @p t_new needs.
      FlowStep<dim>
      flow_step(const double t_new) const;
      double
      smoothing_width() const;
      /// The stress and flow of the accepted state.
      FlowMeasurement<dim>
      measurement() const;

      // Refinement along the surface (fluid_refinement.cc)
      /// Flags the cells along the accepted surface for refinement (up to
      /// Interface refinement levels above the base level) and those far
      /// from it for coarsening; true if any flag is left.
      bool
      flag_cells_near_surface();
      /// Refines along the surface of the initial fields, up to
      /// Interface refinement levels, setting the fields up anew each time.
      void
      refine_initial_mesh();
      /// Follows the surface of the accepted fields: refines, coarsens and
      /// transfers the fields and the flow to the new mesh.
      void
      adapt_mesh();

      /// Transports @p from over the step with the flow's velocity into
      /// @p to.
      void
      transport(const ScalarFields &from, ScalarFields &to);
      /// Largest |u| dt / h over the cells the sample's surface cuts.
      double
      interface_courant_number() const;

      SimulationContext<dim> context;
      FluidSolverParameters  parameters;
      /// Works on 3D tensors: in 2D the third direction is the out-of-plane
      /// one (planar flow) or the hoop direction (axisymmetric).
      FluidLaw<3> law;

      dealii::MappingQ1<dim> mapping;
      /// The level set and the tensor components, and their transport.
      ScalarSpace<dim> scalar_space;
      /// The sample's surface as the zero level set of phi.
      LevelSet<dim> interface;
      /// Velocity and pressure, and the plates' contact.
      StokesProblem<dim> flow;

      ScalarFields fields;      ///< accepted state at t_n, ghosted
      ScalarFields new_fields;  ///< at t_n+1 while a step is solved
      ScalarFields transported; ///< step 1's result, ghosted

      Contact::PlatePair plates; ///< at the step's end
      double             step_length = 0;
      double             minimal_cell_size;
      /// Level of the uniform mesh that Interface refinement starts from.
      unsigned int base_level = 0;
      /// The last step's flow solve.
      FlowSolveReport flow_report;

      /// The scalars' transfer of a checkpoint being written
      /// (fluid_checkpoint.cc).
      std::unique_ptr<
        dealii::parallel::distributed::SolutionTransfer<dim, Vector>>
        scalar_checkpoint_transfer;
    };
  } // namespace Fluid
} // namespace Spheroid

#endif
