#ifndef spheroid_fluid_stokes_problem_h
#define spheroid_fluid_stokes_problem_h

#include <deal.II/base/function.h>
#include <deal.II/base/index_set.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/distributed/solution_transfer.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/affine_constraints.h>

#include <spheroid/contact/active_set.h>
#include <spheroid/core/direct_solver.h>
#include <spheroid/core/simulation_context.h>
#include <spheroid/fluid/flow_terms.h>
#include <spheroid/fluid/flow_vector.h>
#include <spheroid/fluid/fluid_law.h>
#include <spheroid/fluid/fluid_solver_parameters.h>
#include <spheroid/fluid/scalar_space.h>
#include <spheroid/fluid/stokes_solver.h>
#include <spheroid/fluid/surface_terms.h>
#include <spheroid/fluid/transported_fields.h>

#include <memory>
#include <string>
#include <vector>

namespace Spheroid
{
  namespace Fluid
  {
    /// Measures of the flow state last solved.
    struct FlowMeasures
    {
      /// The plates on the sample's surface, computed part [N].
      Contact::PlateForces surface;
      /// The plates on the ambient medium in their regions (the reaction of
      /// the ambient plate forcing), computed part [N].
      Contact::PlateForces ambient;
      unsigned int active_points   = 0; ///< sample points pushed by a plate
      unsigned int switched_points = 0; ///< changed since the last iterate
    };

    /// How a step's Stokes problem went.
    struct FlowSolveReport
    {
      bool         converged = false;
      std::string  failure; ///< why not, for the step's summary
      unsigned int n_solves           = 0;
      unsigned int contact_iterations = 0;
      unsigned int krylov_iterations  = 0; ///< iterative solver, all solves
    };

    /**
     * The Stokes problem of a fluid step: velocity and pressure (Q2-P1disc,
     * or Taylor-Hood Q2-Q1) on the whole box (with cut-cell integration and
     * the direct solver, a cut cell's ambient side has a pressure of its
     * own: the P1disc pressure plus the second component, the jump), with the
     * sample's viscoelastic stress linearised about the transported tensors,
     * the ambient Newtonian medium, the optional terms (inertia, weight,
     * surface tension), and the plates: on the ambient medium a penalty
     * forcing, on the sample's surface the solid's unilateral penalty law,
     * iterated to a fixed active set.
     *
     * The block layout is fixed when the DoFs are distributed: one block
     * for the direct solver, velocity and pressure blocks (DoFs numbered
     * component-wise) for the iterative one, which works on the assembled
     * blocks.
     *
     * The bulk terms are FlowTerm objects, each added only when its physics
     * is on; they share one FlowScratch per cell.  The bulk system is
     * assembled once a step; each contact iterate adds the surface contact
     * to a copy of it.
     */
    template <int dim>
    class StokesProblem
    {
    public:
      StokesProblem(const SimulationContext<dim> &context,
                    const FluidSolverParameters  &parameters,
                    const FluidLaw<3>            &law,
                    const dealii::Mapping<dim>   &mapping,
                    const ScalarSpace<dim>       &scalar_space);

      /// Distributes the DoFs on the current mesh and sizes the system;
      /// the flow is zero.
      void
      setup();

      /// Solves the step for the velocity of t_n+1 with the tensors
      /// @p transported (of t_n), the plates' active set iterated to a
      /// fixed point.
      FlowSolveReport
      solve(const FlowStep<dim>          &step,
            const TransportedFields<dim> &transported);

      /// The step is accepted: its flow becomes the old one.
      void
      accept();
      /// The step is rejected: the flow returns to the old one.
      void
      reject();

      /// Sets the velocity to @p velocity, the pressure to zero.
      void
      set_velocity(const dealii::Function<dim> &velocity);

      /// The velocity and pressure at t_n+1 (ghosted).
      const FlowVector &
      solution() const
      {
        return current;
      }
      const dealii::DoFHandler<dim> &
      dof_handler() const
      {
        return dofs;
      }
      const FlowMeasures &
      measures() const
      {
        return last_measures;
      }
      /// The plates' active set on the sample's surface, with its memory.
      Contact::ActiveSet<dim> &
      active_set()
      {
        return contact_set;
      }
      bool
      first_set_held() const
      {
        return set_held;
      }
      void
      set_first_set_held(const bool held)
      {
        set_held = held;
      }

      /// Mesh changes: prepare before the triangulation changes (the flows
      /// of t_n+1 and t_n go along), finish after it and setup().
      void
      prepare_for_mesh_change();
      void
      finish_mesh_change();
      /// Checkpoints: attach before saving; after loading, setup() then
      /// restore.
      void
      prepare_for_serialization();
      void
      deserialize();
      void
      release_transfer();

      /// Whether the flow carries the pressure jump of the cut cells (its
      /// component dim + 1).
      bool
      has_pressure_jump() const
      {
        return fe.n_components() > dim + 1;
      }

    private:
      /// Holds one velocity DoF of each direction that nothing else fixes
      /// (a scene without plates) at zero.
      void
      anchor_free_translations(const dealii::IndexSet &relevant_dofs);

      using Transfer =
        dealii::parallel::distributed::SolutionTransfer<dim, FlowVector>;

      /// The bulk system (no surface contact) into bulk_matrix/bulk_rhs.
      void
      assemble_bulk(const FlowStep<dim>          &step,
                    const TransportedFields<dim> &transported);
      /// The system of one contact iterate: the bulk plus the plates on the
      /// sample's surface; sets the surface measures.
      void
      assemble_contact_iterate(const FlowStep<dim>          &step,
                               const TransportedFields<dim> &transported,
                               const bool                    first_iterate);
      /// The plates' pull on the ambient medium (the ambient measures).
      void
      measure_ambient_forces(const FlowStep<dim>          &step,
                             const TransportedFields<dim> &transported);
      /// One linear solve into current; false with @p failure set if the
      /// iterative solver did not converge.
      bool
      solve_linear(const bool loose, FlowSolveReport &report);
      FlowVector
      owned_vector() const;

      const SimulationContext<dim> &context;
      const FluidSolverParameters  &parameters;
      const FluidLaw<3>            &law;
      const dealii::Mapping<dim>   &mapping;
      const ScalarSpace<dim>       &scalar_space;

      dealii::FESystem<dim>   fe;
      dealii::DoFHandler<dim> dofs;
      dealii::QGauss<dim>     quadrature;

      /// Owned and relevant DoFs of each block.
      std::vector<dealii::IndexSet>     owned, relevant;
      dealii::AffineConstraints<double> constraints;

      std::vector<std::unique_ptr<FlowTerm<dim>>> bulk_terms;
      AmbientPlateForcing<dim>                    ambient_forcing;
      SurfaceTension<dim>                         surface_tension;
      SurfaceContact<dim>                         surface_contact;

      FlowMatrix   bulk_matrix, matrix;
      FlowVector   bulk_rhs, rhs, owned_solution;
      FlowVector   current, old; ///< ghosted
      DirectSolver direct_solver;
      StokesSolver iterative_solver;

      Contact::ActiveSet<dim> contact_set;
      FlowMeasures            last_measures;
      /// Whether the last step's first contact iterate had the final set
      /// (then this step's first solve is likely its only one).
      bool set_held = false;

      std::unique_ptr<Transfer> transfer;
    };
  } // namespace Fluid
} // namespace Spheroid

#endif
