#ifndef spheroid_fluid_scalar_space_h
#define spheroid_fluid_scalar_space_h

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <spheroid/core/direct_solver.h>
#include <spheroid/fluid/flow_vector.h>

#include <string>
#include <utility>
#include <vector>

namespace Spheroid
{
  namespace Fluid
  {
    /**
     * The Q1 space on the fluid's box that carries the transported scalar
     * fields (the level set and the components of the elastic tensors), and
     * their transport.
     *
     * Every field c obeys dc/dt + u . grad c = 0 between the tensors' local
     * updates.  The theta scheme (Crank-Nicolson by default, implicit Euler
     * with theta = 1) with SUPG (the whole residual tested with
     * N + delta u . grad N, delta = (4/dt^2 + 4 |u|^2/h^2)^-1/2) gives one
     * matrix for all fields, assembled with all right-hand sides in one pass
     * over the cells and factorised once per step.  At open faces where the
     * medium flows in, each field keeps the value it had there (far field),
     * imposed weakly by the upwind flux int |u.n| (c - c_old) N ds.
     */
    template <int dim>
    class ScalarSpace
    {
    public:
      using Vector = dealii::TrilinosWrappers::MPI::Vector;

      /// @p direct_solver and @p metis_ordering choose the solver of the
      /// transport systems (DirectSolver), @p theta the time scheme.
      ScalarSpace(const dealii::parallel::distributed::Triangulation<dim> &tria,
                  const dealii::Mapping<dim> &mapping,
                  const std::string          &direct_solver,
                  const bool                  metis_ordering,
                  const double                theta);

      /// Distributes the DoFs on the current mesh and sets up the hanging
      /// node constraints and the transport system.
      void
      setup();

      const dealii::FE_Q<dim> &
      fe() const
      {
        return finite_element;
      }
      const dealii::DoFHandler<dim> &
      dof_handler() const
      {
        return dofs;
      }
      const dealii::IndexSet &
      owned() const
      {
        return owned_dofs;
      }
      const dealii::IndexSet &
      relevant() const
      {
        return relevant_dofs;
      }
      const dealii::AffineConstraints<double> &
      constraints() const
      {
        return hanging_node_constraints;
      }
      /// Each owned DoF with its position (Q1: a vertex).
      const std::vector<
        std::pair<dealii::types::global_dof_index, dealii::Point<dim>>> &
      owned_dof_positions() const
      {
        return dof_positions;
      }

      /// A ghosted vector of the space (zero).
      Vector
      ghosted_vector() const;
      /// An owned vector of the space (zero).
      Vector
      owned_vector() const;

      /// Transports @p sources (ghosted, at t_n) over a step of length @p dt
      /// with the velocity components of @p flow, a ghosted vector of
      /// @p flow_dofs whose first dim components are the velocity, into
      /// @p targets (ghosted).
      void
      transport(const dealii::DoFHandler<dim>     &flow_dofs,
                const FlowVector                  &flow,
                const std::vector<const Vector *> &sources,
                const std::vector<Vector *>       &targets,
                const double                       dt,
                dealii::TimerOutput               &timer);

    private:
      void
      assemble_transport(const dealii::DoFHandler<dim>     &flow_dofs,
                         const FlowVector                  &flow,
                         const std::vector<const Vector *> &sources,
                         std::vector<Vector>               &right_hand_sides,
                         const double                       dt);

      const dealii::Mapping<dim>       &mapping;
      const double                      theta;
      dealii::FE_Q<dim>                 finite_element;
      dealii::DoFHandler<dim>           dofs;
      dealii::QGauss<dim>               quadrature;
      MPI_Comm                          comm;
      dealii::IndexSet                  owned_dofs, relevant_dofs;
      dealii::AffineConstraints<double> hanging_node_constraints;
      std::vector<
        std::pair<dealii::types::global_dof_index, dealii::Point<dim>>>
                                             dof_positions;
      dealii::TrilinosWrappers::SparseMatrix transport_matrix;
      Vector                                 transport_rhs;
      Vector                                 transport_solution;
      DirectSolver                           transport_solver;
    };
  } // namespace Fluid
} // namespace Spheroid

#endif
