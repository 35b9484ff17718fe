#ifndef spheroid_fluid_fluid_model_h
#define spheroid_fluid_fluid_model_h

#include <deal.II/base/function.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/distributed/solution_transfer.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>
#include <deal.II/non_matching/quadrature_generator.h>

#include <spheroid/contact/active_set.h>
#include <spheroid/core/direct_solver.h>
#include <spheroid/core/physics_model.h>
#include <spheroid/core/simulation_context.h>
#include <spheroid/fluid/fluid_law.h>
#include <spheroid/fluid/level_set.h>
#include <spheroid/fluid/scalar_space.h>
#include <spheroid/fluid/stokes_solver.h>
#include <spheroid/fluid/transported_fields.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace Spheroid
{
  namespace Fluid
  {
    /// Settings of the fluid's discretisation and solvers (subsection
    /// "Fluid solver").
    struct FluidSolverParameters
    {
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);

      double ambient_viscosity = 1e-2;
      /// The ambient plate forcing is this factor times the ambient
      /// viscosity over the squared cell size [Pa s / m^2].
      double       ambient_plate_penalty  = 1000;
      double       interface_thickness    = 1;
      unsigned int max_contact_iterations = 20;
      double       max_interface_courant  = 1;
      bool         reinitialise_level_set = true;
      bool         extend_tensors         = true;
      bool         discontinuous_pressure = true; ///< Q2-P1disc, else Q2-Q1
      double       transport_theta        = 0.5;  ///< 1/2 CN, 1 implicit Euler
      unsigned int interface_refinement   = 0; ///< extra levels at the surface
      /// refine within this many cell sizes of the surface
      double      interface_refinement_width = 3;
      std::string direct_solver              = "Amesos_Mumps";
      bool        metis_ordering             = false;
      /// Stokes solves by FGMRES with a block preconditioner, else direct.
      bool         iterative_stokes      = false;
      double       stokes_tolerance      = 1e-8;
      unsigned int max_stokes_iterations = 300;
    };

    /// Measures of the flow state last assembled.
    struct FlowMeasures
    {
      /// The plates on the sample's surface, computed part [N].
      Contact::PlateForces surface;
      /// The plates on the ambient medium in their regions (the reaction of
      /// the ambient plate forcing), computed part [N].
      Contact::PlateForces ambient;
      unsigned int active_points   = 0; ///< sample points pushed by a plate
      unsigned int free_points     = 0; ///< sample points near a plate, free
      unsigned int switched_points = 0; ///< changed since the last iterate
    };

    /// The flow inside the sample.
    struct SampleFlowMeasures
    {
      double mean_pressure          = 0; ///< [Pa]
      double largest_speed          = 0; ///< [m/s]
      double mean_vertical_velocity = 0; ///< [m/s]
    };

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

      // Set-up and the step (fluid_model.cc)
      void
      setup_flow();
      void
      setup_scalars();
      void
      initialise_fields();
      /// The smallest cell size.
      void
      setup_mesh_data();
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
      // Stokes (fluid_flow.cc)
      /// The step's Stokes system without the plates' contact with the
      /// sample's surface, into flow_bulk_matrix and flow_bulk_rhs: the
      /// part that no contact iterate changes.
      void
      assemble_flow();
      /// The system of one contact iterate: the bulk plus the plates on the
      /// sample's surface, pushing the points of the active set; sets the
      /// contact's measures.
      void
      assemble_contact(const bool first_iterate);
      /// The plates' pull on the ambient medium in their regions, with the
      /// velocity of @p flow (the ambient parts of the measures).
      void
      measure_ambient_forces(const Vector &flow);
      /// The ambient medium's plate forcing P_k at @p x for each plate k
      /// (zero outside its region and near the sample; @p level_set is phi
      /// at x, @p eps the smoothing width).
      std::vector<dealii::Tensor<2, dim>>
      ambient_plate_forcing(const dealii::Point<dim> &x,
                            const double              level_set,
                            const double              eps) const;
      double
      smoothing_width() const;
      /// The plates on the sample's surface (its quadrature in @p cell).
      void
      add_surface_contact(
        const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
        const dealii::NonMatching::ImmersedSurfaceQuadrature<dim>
                                   &surface_quadrature,
        dealii::FullMatrix<double> &cell_matrix,
        dealii::Vector<double>     &cell_rhs);
      /// Surface tension on the sample's surface (Physics/Surface tension).
      void
      add_surface_tension(
        const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
        const dealii::NonMatching::ImmersedSurfaceQuadrature<dim>
                                   &surface_quadrature,
        dealii::FullMatrix<double> &cell_matrix,
        dealii::Vector<double>     &cell_rhs) const;
      // Transport and the local updates (fluid_transport.cc)
      /// Transports @p from over the step with @p velocity_field into @p to.
      void
      transport(const ScalarFields &from,
                ScalarFields       &to,
                const Vector       &velocity_field);
      /// Largest |u| dt / h over the cells the sample's surface cuts.
      double
      interface_courant_number(const Vector &velocity_field) const;
      std::vector<double>
      cell_von_mises_stress() const;
      /// Mean pressure of the sample clear of its smoothed surface (phi <=
      /// -eps), its largest speed and its mean vertical velocity (both over
      /// phi < 0).
      SampleFlowMeasures
      sample_flow_measures() const;
      /// The paper's eq. 21 on the mid-plane: -int sigma_zz over the
      /// section x_(dim-1) = 0 of the whole box, sigma = -p I + tau.
      double
      section_force() const;

      SimulationContext<dim> context;
      FluidSolverParameters  parameters;
      /// Works on 3D tensors: in 2D the third direction is the out-of-plane
      /// one (planar flow) or the hoop direction (axisymmetric).
      FluidLaw<3> law;

      dealii::MappingQ1<dim>  mapping;
      dealii::FESystem<dim>   flow_fe;
      dealii::DoFHandler<dim> flow_dof_handler;
      /// The level set and the tensor components, and their transport.
      ScalarSpace<dim> scalar_space;
      /// The sample's surface as the zero level set of phi.
      LevelSet<dim>       interface;
      dealii::QGauss<dim> quadrature;

      dealii::IndexSet                  flow_owned, flow_relevant;
      dealii::AffineConstraints<double> flow_constraints;

      dealii::TrilinosWrappers::SparseMatrix flow_matrix;
      Vector                                 flow_rhs;
      /// The step's system without the surface contact (assemble_flow).
      dealii::TrilinosWrappers::SparseMatrix flow_bulk_matrix;
      Vector                                 flow_bulk_rhs;
      Vector                                 flow_owned_solution;
      Vector       flow_solution; ///< velocity and pressure at t_n+1, ghosted
      Vector       old_flow_solution; ///< at t_n, ghosted
      DirectSolver flow_solver;
      StokesSolver iterative_flow_solver;
      /// FGMRES iterations of the iterative Stokes solves in the last step.
      unsigned int krylov_iterations = 0;


      ScalarFields fields;      ///< accepted state at t_n, ghosted
      ScalarFields new_fields;  ///< at t_n+1 while a step is solved
      ScalarFields transported; ///< step 1's result, ghosted

      Contact::PlatePair plates;             ///< at the step's end
      double             plate_velocity = 0; ///< of the upper plate [m/s]
      double             penalty;            ///< ambient forcing [Pa s / m^2]
      double             surface_penalty;    ///< sample contact [Pa / m]
      double             step_length = 0;
      double             minimal_cell_size;
      /// Level of the uniform mesh that Interface refinement starts from.
      unsigned int base_level = 0;
      FlowMeasures measures;
      /// The plates' active set on the sample's surface.
      Contact::ActiveSet<dim> active_set;
      unsigned int            contact_iterations = 0;
      /// Whether the last step's first contact iterate had the final set
      /// (then this step's first solve is likely its only one).
      bool first_set_held = false;

      /// The transfers of a checkpoint being written (fluid_checkpoint.cc).
      std::unique_ptr<
        dealii::parallel::distributed::SolutionTransfer<dim, Vector>>
        scalar_checkpoint_transfer, flow_checkpoint_transfer;
    };
  } // namespace Fluid
} // namespace Spheroid

#endif
