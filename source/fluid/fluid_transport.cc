// The fluid's transport of its fields with the flow, and the hooks that
// verify the level set alone.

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

    template <int dim>
    void
    FluidModel<dim>::transport(const ScalarFields &from, ScalarFields &to)
    {
      const bool axisymmetric = context.geometry.is_axisymmetric();
      const std::vector<const Vector *> sources =
        from.transported_vectors(axisymmetric);
      const std::vector<Vector *> targets =
        to.transported_vectors(axisymmetric);
      scalar_space.transport(flow.dof_handler(),
                             flow.solution(),
                             sources,
                             targets,
                             step_length,
                             context.timer);
    }



    template <int dim>
    double
    FluidModel<dim>::interface_courant_number() const
    {
      // The velocity at the vertices of the cells the zero level set cuts.
      const FEValuesExtractors::Vector velocity(0);
      const QTrapezoid<dim>            vertices;
      FEValues<dim>                    values(mapping,
                           flow.dof_handler().get_fe(),
                           vertices,
                           update_values);
      std::vector<Tensor<1, dim>>      u(vertices.size());
      double                           courant = 0;
      for (const auto &cell :
           scalar_space.dof_handler().active_cell_iterators())
        if (cell->is_locally_owned() &&
            LevelSet<dim>::cuts(cell, transported.level_set))
          {
            values.reinit(same_cell<dim>(cell, flow.dof_handler()));
            values[velocity].get_function_values(flow.solution(), u);
            const double h = cell->minimum_vertex_distance();
            for (const Tensor<1, dim> &u_q : u)
              courant = std::max(courant, u_q.norm() * step_length / h);
          }
      return Utilities::MPI::max(courant, context.mpi_communicator);
    }



    template <int dim>
    void
    FluidModel<dim>::move_sample(const Function<dim> &velocity, const double dt)
    {
      step_length = dt;
      plates      = context.geometry.plates(0, false);
      flow.set_velocity(velocity);
      transport(fields, transported);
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
