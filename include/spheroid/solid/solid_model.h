#ifndef spheroid_solid_solid_model_h
#define spheroid_solid_solid_model_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/quadrature_point_data.h>
#include <deal.II/distributed/cell_data_transfer.h>
#include <deal.II/distributed/solution_transfer.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q_cache.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <spheroid/core/direct_solver.h>
#include <spheroid/core/physics_model.h>
#include <spheroid/core/simulation_context.h>
#include <spheroid/solid/viscoelastic_law.h>


#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace Spheroid
{
  namespace Solid
  {
    /// Settings of the solid's discretisation and solvers (subsection
    /// "Solid solver").
    struct SolidSolverParameters
    {
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);

      unsigned int displacement_degree   = 2;
      double       relative_tolerance    = 1e-8;
      double       absolute_tolerance    = 1e-8;
      unsigned int max_newton_iterations = 15;
      unsigned int max_line_search_steps = 5;
      std::string  direct_solver         = "Amesos_Mumps";
      bool         metis_ordering        = false;
    };

    /// Where a surface quadrature point first touched a plate (sticking).
    template <int dim>
    struct SurfacePointHistory
    {
      dealii::Point<dim> anchor;
      bool               has_anchor = false;
      /// The anchor's derivatives with respect to the differentiated
      /// Material entries, one per entry (empty without sensitivities).
      std::vector<dealii::Tensor<1, dim>> anchor_derivatives;
    };

    /// History of one quadrature point; CellDataStorage needs a class.  The
    /// state is three-dimensional in every scene: plane strain has F_zz = 1,
    /// an axisymmetric scene the hoop stretch r/R as F_thth.
    template <int dim>
    struct QuadraturePointHistory
    {
      ViscoelasticState<3> state;
    };

    /// Contact and volume measures of the state last assembled.
    struct StateMeasures
    {
      Contact::PlateForces plate_forces;        ///< computed part [N]
      double               max_penetration = 0; ///< [m]
      double contact_area = 0;    ///< reference area in contact [m^2]
      double volume       = 0;    ///< computed part [m^3]
      bool   valid        = true; ///< false if some J <= 0
    };

    /**
     * The finite-strain viscoelastic solid: Taylor-Hood Q2-Q1
     * displacement-pressure elements on the sample mesh (total Lagrangian
     * integration with the spatial form of stress and tangent), the
     * standard-linear-solid law of ViscoelasticLaw with history in
     * CellDataStorage, rigid plates by penalty on the free surface, Newton with
     * the consistent tangent and a backtracking line search, and a parallel
     * direct solver.
     */
    template <int dim>
    class SolidModel : public PhysicsModel<dim>
    {
    public:
      SolidModel(const SimulationContext<dim> &context,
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

      /// Direct differentiation (solid_sensitivity.cc), with either
      /// friction: sticking anchors carry derivatives of their own.
      bool
      provides_sensitivities() const override;
      void
      enable_sensitivities(const std::vector<std::string> &entries) override;
      std::vector<double>
      force_sensitivities() const override;
      std::vector<double>
      height_sensitivities() const override;

    private:
      using CellIterator =
        typename dealii::DoFHandler<dim>::active_cell_iterator;
      using Vector = dealii::TrilinosWrappers::MPI::Vector;

      struct ScratchData;
      struct CopyData;

      // Set-up (solid_model.cc)
      /// Everything but the mesh and the initial state's assembly.
      void
      setup_system();
      void
      make_constraints();
      void
      setup_history();
      // Assembly (solid_assembly.cc)
      void
      assemble(const bool with_matrix);
      void
      assemble_one_cell(const CellIterator &cell,
                        ScratchData        &scratch,
                        CopyData           &copy,
                        const bool          with_matrix) const;
      /// The plates' tractions on the cell's free-surface faces (rhs,
      /// tangent with @p with_matrix) and their forces in copy.measures.
      void
      add_plate_terms(const CellIterator &cell,
                      ScratchData        &scratch,
                      CopyData           &copy,
                      const bool          with_matrix) const;
      /// The plates' forces on the current solution: the surface terms
      /// alone, without the cells' volume terms.
      Contact::PlateForces
      plate_forces() const;
      void
      update_history();
      std::vector<double>
      cell_von_mises_stress() const;
      // Newton (solid_model.cc)
      double
      residual_norm() const;
      /// Largest displacement entry of the Newton update [m].
      double
      displacement_update_size() const;
      /// The Newton update for the residual in system_rhs; with
      /// @p refactorise = false the last tangent's factors are used again.
      void
      solve_linear_system(const bool refactorise);
      void
      set_solution(const Vector &owned);
      /// The lowest and the highest current height of the nodes [m].
      std::pair<double, double>
      vertical_extent() const;
      double
      current_height() const;
      /// The derivative of current_height() along @p displacement_rate (an
      /// owned vector).
      double
      height_rate(const Vector &displacement_rate) const;
      // Sensitivities (solid_sensitivity.cc)
      /// At the converged state of the step being accepted, before the
      /// history moves on: the derivatives of the solution, of force and
      /// height, and of the new history, for every enabled entry.
      void
      compute_sensitivities();
      /// The new states at the quadrature points for the solution
      /// @p displacement, from the states now stored (shifted by
      /// @p state_shift times the stored sensitivities of entry @p entry,
      /// if @p entry >= 0) with @p step_law.
      std::vector<ViscoelasticState<3>>
      updated_states(const Vector             &displacement,
                     const ViscoelasticLaw<3> &step_law,
                     const int                 entry,
                     const double              state_shift) const;

      SimulationContext<dim> context;
      SolidSolverParameters  parameters;
      ViscoelasticLaw<3>     law; ///< on the 3D deformation gradient

      dealii::FESystem<dim>   fe;
      dealii::DoFHandler<dim> dof_handler;
      /// Degree-k mapping of the reference mesh, with its support points
      /// computed once: the manifolds (transfinite interpolation inside the
      /// sphere) are too expensive to ask at every assembly.
      dealii::MappingQCache<dim>        mapping;
      dealii::QGauss<dim>               quadrature;
      dealii::QGauss<dim - 1>           face_quadrature;
      dealii::IndexSet                  locally_owned_dofs;
      dealii::IndexSet                  locally_relevant_dofs;
      dealii::IndexSet                  pressure_dofs;
      dealii::AffineConstraints<double> constraints;

      dealii::TrilinosWrappers::SparseMatrix system_matrix;
      Vector                                 system_rhs; ///< -residual (owned)
      Vector                                 newton_update; ///< owned
      Vector solution;       ///< current iterate, ghosted
      Vector solution_owned; ///< current iterate, owned
      Vector old_solution;   ///< accepted state at t_n, ghosted
      Vector older_solution; ///< accepted state at t_{n-1}, ghosted

      /// Direct solver on system_matrix, with its symbolic factorisation
      /// kept from the first solve.
      DirectSolver direct_solver;

      dealii::CellDataStorage<CellIterator, QuadraturePointHistory<dim>>
        history;
      dealii::CellDataStorage<CellIterator, SurfacePointHistory<dim>>
        surface_history;

      /// Owned vertical displacement DoFs with their reference height.
      std::vector<std::pair<dealii::types::global_dof_index, double>>
        vertical_dofs;

      Contact::PlatePair plates;          ///< plates at the step's end
      double             normal_penalty;  ///< [Pa/m]
      double             step_length = 0; ///< dt of the step being solved
      double             previous_step_length   = 0;
      double             previous_approach_rate = 0;
      double             step_approach_rate     = 0;
      StateMeasures      measures; ///< of the last assembly
      double             initial_volume = 0;
      double             force_scale;             ///< G0 R^(dim-1) [N, 2D: N/m]
      double             pressure_residual_scale; ///< G0 / R [Pa/m]
      unsigned int       linear_iterations = 0;
      /// The direct solver's factors may start the next step's Newton
      /// iteration: false before the first step, after a rejected step and
      /// after a checkpoint (written or read), where every run refactorises.
      bool factors_carry_over = false;
      /// The contact area of the last tangent assembled: its factors are
      /// kept only while the plates touch the same surface points.
      double tangent_contact_area = -1;

      /// The transfers of a checkpoint being written (solid_checkpoint.cc).
      std::unique_ptr<
        dealii::parallel::distributed::SolutionTransfer<dim, Vector>>
        solution_transfer;
      std::unique_ptr<
        dealii::parallel::distributed::
          CellDataTransfer<dim, dim, std::vector<std::vector<double>>>>
                                       history_transfer;
      std::vector<std::vector<double>> packed_history;

      /// The Material entries differentiated, the derivatives of force and
      /// height at the last accepted state, and per quadrature point (in
      /// the order of the locally owned cells) the derivatives of its
      /// state, one per entry.
      std::vector<std::string>                       sensitivity_entries;
      std::vector<double>                            force_derivatives;
      std::vector<double>                            height_derivatives;
      std::vector<std::vector<ViscoelasticState<3>>> state_derivatives;
      /// The derivatives of the solution at the state last solved and at
      /// the last accepted one (owned), one per entry: with sticking
      /// plates a point that touches takes its anchor from the accepted
      /// state.
      std::vector<Vector> solution_derivatives, old_solution_derivatives;
      /// The cell size that the plates' penalty is scaled by [m].
      double penalty_cell_size = 0;
    };
  } // namespace Solid
} // namespace Spheroid

#endif
