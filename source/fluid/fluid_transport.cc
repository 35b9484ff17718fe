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
    {} // namespace



    template <int dim>
    void
    FluidModel<dim>::transport(const ScalarFields &from,
                               ScalarFields       &to,
                               const Vector       &velocity_field)
    {
      const bool axisymmetric = context.geometry.is_axisymmetric();
      const std::vector<const Vector *> sources =
        from.transported_vectors(axisymmetric);
      const std::vector<Vector *> targets =
        to.transported_vectors(axisymmetric);
      scalar_space.transport(flow_dof_handler,
                             velocity_field,
                             sources,
                             targets,
                             step_length,
                             context.timer);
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
