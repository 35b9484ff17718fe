#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <spheroid/fluid/field_tools.h>
#include <spheroid/fluid/scalar_space.h>
#include <spheroid/geometry/sample_shape.h>

#include <cmath>
#include <map>

namespace Spheroid
{
  namespace Fluid
  {
    using namespace dealii;

    namespace
    {
      /// SUPG parameter of a time step for advection with speed |u| on a
      /// cell of size h.
      template <int dim>
      double
      supg_parameter(const double dt, const Tensor<1, dim> &u, const double h)
      {
        return 1 / std::sqrt(4 / (dt * dt) + 4 * u.norm_square() / (h * h));
      }
    } // namespace



    template <int dim>
    ScalarSpace<dim>::ScalarSpace(
      const parallel::distributed::Triangulation<dim> &tria,
      const Mapping<dim>                              &mapping,
      const std::string                               &direct_solver,
      const bool                                       metis_ordering,
      const double                                     theta)
      : mapping(mapping)
      , theta(theta)
      , finite_element(1)
      , dofs(tria)
      , quadrature(3)
      , comm(tria.get_communicator())
      , transport_solver(direct_solver,
                         "Fluid solver/Direct solver",
                         metis_ordering)
    {}



    template <int dim>
    void
    ScalarSpace<dim>::setup()
    {
      // The solver first: its factors refer to the old matrix and vectors.
      transport_solver.reset();
      dofs.distribute_dofs(finite_element);
      owned_dofs = dofs.locally_owned_dofs();
      DoFTools::extract_locally_relevant_dofs(dofs, relevant_dofs);
      hanging_node_constraints.clear();
      hanging_node_constraints.reinit(relevant_dofs);
      DoFTools::make_hanging_node_constraints(dofs, hanging_node_constraints);
      hanging_node_constraints.close();

      TrilinosWrappers::SparsityPattern sparsity(owned_dofs,
                                                 owned_dofs,
                                                 relevant_dofs,
                                                 comm);
      DoFTools::make_sparsity_pattern(dofs,
                                      sparsity,
                                      hanging_node_constraints,
                                      false,
                                      Utilities::MPI::this_mpi_process(comm));
      sparsity.compress();
      transport_matrix.reinit(sparsity);
      transport_rhs.reinit(owned_dofs, comm);
      transport_solution.reinit(owned_dofs, comm);

      std::map<types::global_dof_index, Point<dim>> support_points;
      DoFTools::map_dofs_to_support_points(mapping, dofs, support_points);
      dof_positions.clear();
      for (const auto &[dof, x] : support_points)
        if (owned_dofs.is_element(dof))
          dof_positions.emplace_back(dof, x);
    }



    template <int dim>
    typename ScalarSpace<dim>::Vector
    ScalarSpace<dim>::ghosted_vector() const
    {
      return Vector(owned_dofs, relevant_dofs, comm);
    }



    template <int dim>
    typename ScalarSpace<dim>::Vector
    ScalarSpace<dim>::owned_vector() const
    {
      return Vector(owned_dofs, comm);
    }



    template <int dim>
    void
    ScalarSpace<dim>::assemble_transport(
      const DoFHandler<dim>             &flow_dofs,
      const FlowVector                  &velocity_field,
      const std::vector<const Vector *> &sources,
      std::vector<Vector>               &right_hand_sides,
      const double                       step_length)
    {
      const FEValuesExtractors::Vector velocity(0);
      FEValues<dim>                    scalar_values(mapping,
                                  finite_element,
                                  quadrature,
                                  update_values | update_gradients |
                                    update_JxW_values);
      FEValues<dim>                    flow_values(mapping,
                                flow_dofs.get_fe(),
                                quadrature,
                                update_values);
      // The upwind flux at open faces where the medium flows in.
      const QGauss<dim - 1> face_quadrature(2);
      FEFaceValues<dim>     face_values(mapping,
                                    finite_element,
                                    face_quadrature,
                                    update_values | update_normal_vectors |
                                      update_JxW_values);
      FEFaceValues<dim>     flow_face_values(mapping,
                                         flow_dofs.get_fe(),
                                         face_quadrature,
                                         update_values);

      const unsigned int n_q      = quadrature.size();
      const unsigned int n_face_q = face_quadrature.size();
      const unsigned int n_dofs   = finite_element.n_dofs_per_cell();
      const unsigned int n_fields = sources.size();
      FullMatrix<double> cell_matrix(n_dofs, n_dofs);
      std::vector<dealii::Vector<double>> cell_rhs(
        n_fields, dealii::Vector<double>(n_dofs));
      std::vector<types::global_dof_index>     dof_indices(n_dofs);
      std::vector<Tensor<1, dim>>              u(n_q), u_face(n_face_q);
      std::vector<std::vector<Tensor<1, dim>>> grad_c_old(
        n_fields, std::vector<Tensor<1, dim>>(n_q));
      // theta = 1: implicit Euler; 1/2: Crank-Nicolson (second order, no
      // damping of a surface that turns).
      std::vector<std::vector<double>> c_old(n_fields,
                                             std::vector<double>(n_q)),
        c_face(n_fields, std::vector<double>(n_face_q));
      std::vector<double> test(n_dofs);

      transport_matrix = 0;
      for (Vector &rhs : right_hand_sides)
        rhs = 0;
      for (const auto &cell : dofs.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            scalar_values.reinit(cell);
            flow_values.reinit(same_cell<dim>(cell, flow_dofs));
            flow_values[velocity].get_function_values(velocity_field, u);
            for (unsigned int k = 0; k < n_fields; ++k)
              {
                scalar_values.get_function_values(*sources[k], c_old[k]);
                if (theta < 1)
                  scalar_values.get_function_gradients(*sources[k],
                                                       grad_c_old[k]);
              }
            const double h = cell->diameter() / std::sqrt(1. * dim);
            cell_matrix    = 0;
            for (auto &r : cell_rhs)
              r = 0;
            for (unsigned int q = 0; q < n_q; ++q)
              {
                const double delta = supg_parameter(step_length, u[q], h);
                const double JxW   = scalar_values.JxW(q);
                for (unsigned int i = 0; i < n_dofs; ++i)
                  test[i] = scalar_values.shape_value(i, q) +
                            delta * (u[q] * scalar_values.shape_grad(i, q));
                for (unsigned int i = 0; i < n_dofs; ++i)
                  {
                    for (unsigned int j = 0; j < n_dofs; ++j)
                      cell_matrix(i, j) +=
                        (scalar_values.shape_value(j, q) / step_length +
                         theta * (u[q] * scalar_values.shape_grad(j, q))) *
                        test[i] * JxW;
                    for (unsigned int k = 0; k < n_fields; ++k)
                      cell_rhs[k](i) +=
                        (c_old[k][q] / step_length -
                         (theta < 1 ? (1 - theta) * (u[q] * grad_c_old[k][q]) :
                                      0.)) *
                        test[i] * JxW;
                  }
              }

            if (cell->at_boundary())
              for (const unsigned int f : cell->face_indices())
                if (cell->face(f)->at_boundary() &&
                    cell->face(f)->boundary_id() ==
                      Geometry::BoundaryId::free_surface)
                  {
                    face_values.reinit(cell, f);
                    flow_face_values.reinit(same_cell<dim>(cell, flow_dofs), f);
                    flow_face_values[velocity].get_function_values(
                      velocity_field, u_face);
                    for (unsigned int k = 0; k < n_fields; ++k)
                      face_values.get_function_values(*sources[k], c_face[k]);
                    for (unsigned int q = 0; q < n_face_q; ++q)
                      {
                        const double inflow =
                          -(u_face[q] * face_values.normal_vector(q));
                        if (inflow <= 0)
                          continue;
                        for (unsigned int i = 0; i < n_dofs; ++i)
                          {
                            const double w = inflow *
                                             face_values.shape_value(i, q) *
                                             face_values.JxW(q);
                            for (unsigned int j = 0; j < n_dofs; ++j)
                              cell_matrix(i, j) +=
                                w * face_values.shape_value(j, q);
                            for (unsigned int k = 0; k < n_fields; ++k)
                              cell_rhs[k](i) += w * c_face[k][q];
                          }
                      }
                  }

            cell->get_dof_indices(dof_indices);
            hanging_node_constraints.distribute_local_to_global(
              cell_matrix, dof_indices, transport_matrix);
            for (unsigned int k = 0; k < n_fields; ++k)
              hanging_node_constraints.distribute_local_to_global(
                cell_rhs[k], dof_indices, right_hand_sides[k]);
          }
      transport_matrix.compress(VectorOperation::add);
      for (Vector &rhs : right_hand_sides)
        rhs.compress(VectorOperation::add);
    }



    template <int dim>
    void
    ScalarSpace<dim>::transport(const DoFHandler<dim>             &flow_dofs,
                                const FlowVector                  &flow,
                                const std::vector<const Vector *> &sources,
                                const std::vector<Vector *>       &targets,
                                const double                       dt,
                                TimerOutput                       &timer)
    {
      std::vector<Vector> right_hand_sides(sources.size(), owned_vector());
      {
        TimerOutput::Scope scope(timer, "transport assembly");
        assemble_transport(flow_dofs, flow, sources, right_hand_sides, dt);
      }
      TimerOutput::Scope scope(timer, "transport solve");
      for (unsigned int k = 0; k < sources.size(); ++k)
        {
          transport_rhs = right_hand_sides[k];
          transport_solver.solve(transport_matrix,
                                 transport_solution,
                                 transport_rhs,
                                 k == 0);
          hanging_node_constraints.distribute(transport_solution);
          *targets[k] = transport_solution;
        }
    }



    template class ScalarSpace<2>;
    template class ScalarSpace<3>;
  } // namespace Fluid
} // namespace Spheroid
