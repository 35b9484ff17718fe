// Transport of the level set and the elastic tensors (ScalarSpace), the
// tensors' local update, the volume correction and the interface measures
// of the fluid.

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/hp/q_collection.h>
#include <deal.II/non_matching/fe_immersed_values.h>
#include <deal.II/non_matching/quadrature_generator.h>
#include <deal.II/numerics/vector_tools.h>

#include <spheroid/fluid/field_tools.h>
#include <spheroid/fluid/fluid_model.h>

#include <cmath>
#include <limits>

namespace Spheroid
{
  namespace Fluid
  {
    using namespace dealii;

    namespace
    {
      /// Sylvester's criterion: all leading principal minors positive.
      bool
      is_positive_definite(const SymmetricTensor<2, 3> &t)
      {
        return t[0][0] > 0 && t[0][0] * t[1][1] - t[0][1] * t[0][1] > 0 &&
               determinant(t) > 0;
      }
    } // namespace



    template <int dim>
    void
    FluidModel<dim>::transport(const ScalarFields &from,
                               ScalarFields       &to,
                               const Vector       &velocity_field)
    {
      std::vector<const Vector *> sources = {&from.level_set};
      std::vector<Vector *>       targets = {&to.level_set};
      for (unsigned int c = 0; c < n_tensor_components; ++c)
        {
          sources.push_back(&from.maxwell[c]);
          targets.push_back(&to.maxwell[c]);
          sources.push_back(&from.total[c]);
          targets.push_back(&to.total[c]);
        }
      if (context.geometry.is_axisymmetric())
        {
          sources.push_back(&from.maxwell_hoop);
          targets.push_back(&to.maxwell_hoop);
          sources.push_back(&from.total_hoop);
          targets.push_back(&to.total_hoop);
        }
      scalar_space.transport(flow_dof_handler,
                             velocity_field,
                             sources,
                             targets,
                             step_length,
                             context.timer);
    }



    template <int dim>
    void
    FluidModel<dim>::update_tensors(const Vector &velocity_field,
                                    ScalarFields &updated)
    {
      TimerOutput::Scope               scope(context.timer, "tensor update");
      const FEValuesExtractors::Vector velocity(0);
      // Each node's tensors are updated with the sample's velocity gradient
      // lumped to that node (its H-weighted mean over the cells around the
      // node): a node changes by its own step deformation only, so nothing
      // is averaged from step to step (a projection from the quadrature
      // points would smooth the tensors once a step and spread the surface's
      // deficit into the sample).
      // Where a node's transported tensors are not positive definite (SUPG
      // overshoots at a surface that leaves a plate) or its gradient would
      // fold the step's deformation, the node takes the lumped projection
      // of the tensors updated at the quadrature points around it: a
      // positive-weighted mean of positive definite tensors.
      const QGauss<dim>  nodal_quadrature(2);
      FEValues<dim>      scalar_values(mapping,
                                  scalar_space.fe(),
                                  nodal_quadrature,
                                  update_values | update_JxW_values);
      FEValues<dim>      flow_values(mapping,
                                flow_fe,
                                nodal_quadrature,
                                update_values | update_gradients |
                                  update_quadrature_points);
      const unsigned int n_q    = nodal_quadrature.size();
      const unsigned int n_dofs = scalar_space.fe().n_dofs_per_cell();
      std::vector<types::global_dof_index> dof_indices(n_dofs);
      std::vector<Tensor<2, dim>>          L(n_q);
      std::vector<Tensor<1, dim>>          v(n_q);
      const bool axisymmetric = context.geometry.is_axisymmetric();
      ScalarValuesAtPoints<dim> scalars(n_q, axisymmetric);
      const double              eps = smoothing_width();

      // Sums over the cells around each node, writable on ghost nodes too.
      const MPI_Comm comm     = context.mpi_communicator;
      const auto     node_sum = [&]() {
        Vector sum;
        sum.reinit(scalar_space.owned(), scalar_space.relevant(), comm, true);
        return sum;
      };
      Vector weight = node_sum(), support = node_sum();
      // The in-plane components, then (axisymmetric) the hoop ones.
      const unsigned int n_stored =
        n_tensor_components + (axisymmetric ? 1 : 0);
      std::vector<Vector> A_sum(n_stored), B_sum(n_stored);
      for (unsigned int c = 0; c < n_stored; ++c)
        {
          A_sum[c] = node_sum();
          B_sum[c] = node_sum();
        }
      // The 3D velocity gradient, component (a, b) at 3 a + b.
      std::vector<Vector> L_sum(9);
      for (Vector &sum : L_sum)
        sum = node_sum();
      const auto stored_index = [](const unsigned int c) {
        return c < n_tensor_components ?
                 SymmetricTensor<2, dim>::unrolled_to_component_indices(c) :
                 TableIndices<2>(2, 2);
      };

      for (const auto &cell :
           scalar_space.dof_handler().active_cell_iterators())
        if (cell->is_locally_owned())
          {
            scalar_values.reinit(cell);
            flow_values.reinit(same_cell<dim>(cell, flow_dof_handler));
            flow_values[velocity].get_function_gradients(velocity_field, L);
            flow_values[velocity].get_function_values(velocity_field, v);
            scalars.evaluate(scalar_values, transported);
            cell->get_dof_indices(dof_indices);
            for (unsigned int q = 0; q < n_q; ++q)
              {
                // Only sample material updates the tensors: the ambient
                // medium's velocity gradients (large where it is squeezed
                // out of a narrow gap) must not leak into the nodes on the
                // sample's surface.
                const double H = smoothed_heaviside(-scalars.level_set[q], eps);
                for (unsigned int i = 0; i < n_dofs; ++i)
                  support(dof_indices[i]) +=
                    scalar_values.shape_value(i, q) * scalar_values.JxW(q);
                const double hoop_rate =
                  axisymmetric ? v[q][0] / flow_values.quadrature_point(q)[0] :
                                 0.;
                const Tensor<2, 3> L_3d = embedded<dim>(L[q], hoop_rate);
                if (H == 0 || !law.admissible(L_3d))
                  continue;
                const ElasticTensors<3> tensors =
                  law.updated_tensors(scalars.tensors(q), L_3d);
                for (unsigned int i = 0; i < n_dofs; ++i)
                  {
                    const double w = H * scalar_values.shape_value(i, q) *
                                     scalar_values.JxW(q);
                    weight(dof_indices[i]) += w;
                    for (unsigned int c = 0; c < n_stored; ++c)
                      {
                        const auto index = stored_index(c);
                        A_sum[c](dof_indices[i]) += w * tensors.maxwell[index];
                        B_sum[c](dof_indices[i]) += w * tensors.total[index];
                      }
                    for (unsigned int a = 0; a < 3; ++a)
                      for (unsigned int b = 0; b < 3; ++b)
                        L_sum[3 * a + b](dof_indices[i]) += w * L_3d[a][b];
                  }
              }
          }
      weight.compress(VectorOperation::add);
      support.compress(VectorOperation::add);
      for (unsigned int c = 0; c < n_stored; ++c)
        {
          A_sum[c].compress(VectorOperation::add);
          B_sum[c].compress(VectorOperation::add);
        }
      for (Vector &sum : L_sum)
        sum.compress(VectorOperation::add);

      std::vector<Vector> A(n_stored), B(n_stored);
      for (unsigned int c = 0; c < n_stored; ++c)
        {
          A[c].reinit(scalar_space.owned(), comm);
          B[c].reinit(scalar_space.owned(), comm);
        }
      for (const types::global_dof_index i : scalar_space.owned())
        {
          // Nodes without sample material around them keep the tensors at
          // rest.
          ElasticTensors<3> tensors = ElasticTensors<3>::identity();
          if (weight(i) > 0)
            {
              SymmetricTensor<2, dim> maxwell, total;
              for (unsigned int c = 0; c < n_tensor_components; ++c)
                {
                  maxwell[stored_index(c)] = transported.maxwell[c](i);
                  total[stored_index(c)]   = transported.total[c](i);
                }
              const ElasticTensors<3> transported_here{
                embedded<dim>(maxwell,
                              axisymmetric ? transported.maxwell_hoop(i) : 1.),
                embedded<dim>(total,
                              axisymmetric ? transported.total_hoop(i) : 1.)};
              Tensor<2, 3> L_node;
              for (unsigned int a = 0; a < 3; ++a)
                for (unsigned int b = 0; b < 3; ++b)
                  L_node[a][b] = L_sum[3 * a + b](i) / weight(i);
              if (weight(i) >= 0.5 * support(i) &&
                  is_positive_definite(transported_here.maxwell) &&
                  is_positive_definite(transported_here.total) &&
                  law.admissible(L_node))
                tensors = law.updated_tensors(transported_here, L_node);
              else
                for (unsigned int c = 0; c < n_stored; ++c)
                  {
                    tensors.maxwell[stored_index(c)] = A_sum[c](i) / weight(i);
                    tensors.total[stored_index(c)]   = B_sum[c](i) / weight(i);
                  }
            }
          for (unsigned int c = 0; c < n_stored; ++c)
            {
              A[c](i) = tensors.maxwell[stored_index(c)];
              B[c](i) = tensors.total[stored_index(c)];
            }
        }
      for (unsigned int c = 0; c < n_stored; ++c)
        {
          A[c].compress(VectorOperation::insert);
          B[c].compress(VectorOperation::insert);
          scalar_space.constraints().distribute(A[c]);
          scalar_space.constraints().distribute(B[c]);
          (c < n_tensor_components ? updated.maxwell[c] :
                                     updated.maxwell_hoop) = A[c];
          (c < n_tensor_components ? updated.total[c] : updated.total_hoop) =
            B[c];
        }
    }



    template <int dim>
    double
    FluidModel<dim>::interface_courant_number(
      const Vector &velocity_field) const
    {
      // The velocity at the vertices of the cells the zero level set cuts.
      const FEValuesExtractors::Vector velocity(0);
      const QTrapezoid<dim>            vertices;
      FEValues<dim> values(mapping, flow_fe, vertices, update_values);
      std::vector<Tensor<1, dim>> u(vertices.size());
      double                      courant = 0;
      for (const auto &cell :
           scalar_space.dof_handler().active_cell_iterators())
        if (cell->is_locally_owned() &&
            LevelSet<dim>::cuts(cell, transported.level_set))
          {
            values.reinit(same_cell<dim>(cell, flow_dof_handler));
            values[velocity].get_function_values(velocity_field, u);
            const double h = cell->minimum_vertex_distance();
            for (const Tensor<1, dim> &u_q : u)
              courant = std::max(courant, u_q.norm() * step_length / h);
          }
      return Utilities::MPI::max(courant, context.mpi_communicator);
    }



    template <int dim>
    std::pair<double, double>
    FluidModel<dim>::tensor_eigenvalue_range(const ScalarFields &f) const
    {
      double smallest = std::numeric_limits<double>::max();
      double largest  = std::numeric_limits<double>::lowest();
      for (const types::global_dof_index i : scalar_space.owned())
        if (f.level_set(i) < 0)
          for (const auto &[tensor, hoop] :
               {std::make_pair(&f.maxwell, &f.maxwell_hoop),
                std::make_pair(&f.total, &f.total_hoop)})
            {
              SymmetricTensor<2, dim> t;
              for (unsigned int c = 0; c < n_tensor_components; ++c)
                t[SymmetricTensor<2, dim>::unrolled_to_component_indices(c)] =
                  (*tensor)[c](i);
              const auto values = eigenvalues(t);
              smallest          = std::min(smallest, values[dim - 1]);
              largest           = std::max(largest, values[0]);
              // The hoop component is an eigenvalue of its own.
              if (context.geometry.is_axisymmetric())
                {
                  smallest = std::min(smallest, (*hoop)(i));
                  largest  = std::max(largest, (*hoop)(i));
                }
            }
      const MPI_Comm comm = context.mpi_communicator;
      return {Utilities::MPI::min(smallest, comm),
              Utilities::MPI::max(largest, comm)};
    }



    namespace
    {
      /// A velocity field as the flow system's function (pressure 0).
      template <int dim>
      class FlowFromVelocity : public Function<dim>
      {
      public:
        explicit FlowFromVelocity(const Function<dim> &velocity)
          : Function<dim>(dim + 1)
          , velocity(velocity)
        {}

        double
        value(const Point<dim> &x, const unsigned int component) const override
        {
          return component < dim ? velocity.value(x, component) : 0.;
        }

      private:
        const Function<dim> &velocity;
      };
    } // namespace



    template <int dim>
    void
    FluidModel<dim>::move_sample(const Function<dim> &velocity, const double dt)
    {
      AssertDimension(velocity.n_components, dim);
      step_length = dt;
      plates      = context.geometry.plates(0, false);
      VectorTools::interpolate(mapping,
                               flow_dof_handler,
                               FlowFromVelocity<dim>(velocity),
                               flow_owned_solution);
      flow_solution = flow_owned_solution;
      transport(fields, transported, flow_solution);
      new_fields = transported;
      interface.restore_volume(new_fields.level_set, plates);
      if (parameters.reinitialise_level_set)
        interface.reinitialise(new_fields.level_set);
      accept_time_step();
    }



    template <int dim>
    double
    FluidModel<dim>::sample_volume() const
    {
      return context.geometry.volume_factor() *
             interface.volume_and_area(fields.level_set).first;
    }



    template <int dim>
    double
    FluidModel<dim>::surface_error(const Function<dim> &exact) const
    {
      double error = 0;
      for (const Point<dim> &x :
           interface.surface_points(fields.level_set, nullptr))
        error = std::max(error, std::abs(exact.value(x)));
      return Utilities::MPI::max(error, context.mpi_communicator);
    }



    template <int dim>
    double
    FluidModel<dim>::level_set_error(const Function<dim> &exact,
                                     const double         band) const
    {
      double error = 0;
      for (const auto &[dof, x] : scalar_space.owned_dof_positions())
        {
          const double d = exact.value(x);
          if (std::abs(d) < band)
            error = std::max(error, std::abs(fields.level_set(dof) - d));
        }
      return Utilities::MPI::max(error, context.mpi_communicator);
    }



    template class FluidModel<2>;
    template class FluidModel<3>;
  } // namespace Fluid
} // namespace Spheroid
