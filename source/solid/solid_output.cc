// The solid model's statistics and fields.

#include <deal.II/base/utilities.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/data_postprocessor.h>

#include <spheroid/io/cell_table.h>
#include <spheroid/solid/solid_model.h>

#include <algorithm>
#include <limits>

namespace Spheroid
{
  namespace Solid
  {
    using namespace dealii;

    template <int dim>
    std::pair<double, double>
    SolidModel<dim>::vertical_extent() const
    {
      double lowest  = std::numeric_limits<double>::max();
      double highest = -std::numeric_limits<double>::max();
      for (const auto &[dof, z] : vertical_dofs)
        {
          const double current = z + solution_owned[dof];
          lowest               = std::min(lowest, current);
          highest              = std::max(highest, current);
        }
      return {Utilities::MPI::min(lowest, context.mpi_communicator),
              Utilities::MPI::max(highest, context.mpi_communicator)};
    }



    template <int dim>
    double
    SolidModel<dim>::current_height() const
    {
      const auto [lowest, highest] = vertical_extent();
      return context.geometry.height_from_extent(lowest, highest);
    }



    template <int dim>
    double
    SolidModel<dim>::height_rate(const Vector &displacement_rate) const
    {
      // The height is an extent of the nodes: its directional derivative
      // is the largest rate among the highest nodes less the smallest among
      // the lowest (a difference quotient of the extent would resolve a
      // rate that nearly vanishes, as a held height's, only to the
      // positions' round-off).
      const auto [lowest, highest] = vertical_extent();
      const MPI_Comm comm          = context.mpi_communicator;
      double         lowest_rate   = std::numeric_limits<double>::max();
      double         highest_rate  = -std::numeric_limits<double>::max();
      for (const auto &[dof, z] : vertical_dofs)
        {
          const double current = z + solution_owned[dof];
          if (current == lowest)
            lowest_rate = std::min(lowest_rate, displacement_rate[dof]);
          if (current == highest)
            highest_rate = std::max(highest_rate, displacement_rate[dof]);
        }
      lowest_rate  = Utilities::MPI::min(lowest_rate, comm);
      highest_rate = Utilities::MPI::max(highest_rate, comm);
      return context.geometry.height_from_extent(lowest_rate, highest_rate) -
             context.geometry.height_from_extent(0, 0);
    }



    template <int dim>
    void
    SolidModel<dim>::add_statistics(IO::StatisticsTable &statistics)
    {
      const Geometry::SampleGeometry<dim> &geometry = context.geometry;
      statistics.add_value("height", current_height());
      statistics.add_value("force",
                           measures.plate_forces.upper *
                             geometry.force_factor());
      statistics.add_value("lower_plate_force",
                           measures.plate_forces.reported_lower(
                             geometry.is_reduced()) *
                             geometry.force_factor());
      statistics.add_value("volume",
                           measures.volume * geometry.volume_factor());
      statistics.add_value("volume_change",
                           measures.volume / initial_volume - 1);
      statistics.add_value("max_penetration", measures.max_penetration);
      statistics.add_value("contact_area",
                           measures.contact_area * geometry.force_factor());
      statistics.add_value("dofs", dof_handler.n_dofs());
    }



    namespace
    {
      /// Penalty pressure of the plates at the output points: it lives on
      /// the surface (inside the sample it is zero but where an element
      /// penetrates).
      template <int dim>
      class ContactPressure : public DataPostprocessorScalar<dim>
      {
      public:
        ContactPressure(const Contact::PlatePair &plates, const double penalty)
          : DataPostprocessorScalar<dim>("contact_pressure",
                                         update_values |
                                           update_quadrature_points)
          , plates(plates)
          , penalty(penalty)
        {}

        void
        evaluate_vector_field(
          const DataPostprocessorInputs::Vector<dim> &inputs,
          std::vector<dealii::Vector<double>>        &computed) const override
        {
          for (unsigned int q = 0; q < inputs.evaluation_points.size(); ++q)
            {
              Point<dim> x = inputs.evaluation_points[q];
              for (unsigned int d = 0; d < dim; ++d)
                x[d] += inputs.solution_values[q][d];
              double pressure = 0;
              for (const auto &plate : plates.plates)
                pressure = std::max(pressure, penalty * plate.penetration(x));
              computed[q](0) = pressure;
            }
        }

      private:
        const Contact::PlatePair plates;
        const double             penalty;
      };
    } // namespace



    template <int dim>
    void
    SolidModel<dim>::write_fields(const double t)
    {
      if (!context.field_output.enabled)
        return;
      std::vector<std::string> names(dim, "displacement");
      names.emplace_back("pressure");
      std::vector<DataComponentInterpretation::DataComponentInterpretation>
        interpretation(
          dim, DataComponentInterpretation::component_is_part_of_vector);
      interpretation.push_back(
        DataComponentInterpretation::component_is_scalar);

      DataOut<dim> data_out;
      data_out.attach_dof_handler(dof_handler);
      data_out.add_data_vector(solution,
                               names,
                               DataOut<dim>::type_dof_data,
                               interpretation);
      const ContactPressure<dim> contact_pressure(plates, normal_penalty);
      data_out.add_data_vector(solution, contact_pressure);

      const std::vector<double> q = cell_von_mises_stress();
      dealii::Vector<float>     von_mises(q.begin(), q.end());
      data_out.add_data_vector(von_mises, "von_mises");
      dealii::Vector<float> subdomain(context.triangulation.n_active_cells());
      subdomain = context.triangulation.locally_owned_subdomain();
      data_out.add_data_vector(subdomain, "subdomain");

      data_out.build_patches(mapping,
                             context.field_output.n_subdivisions,
                             DataOut<dim>::curved_inner_cells);
      context.field_output.write(data_out,
                                 t,
                                 context.run.output_directory,
                                 context.mpi_communicator);

      // The von Mises stress once more, one row per cell at the current
      // position of its centre (the last one written is the end time's).
      Point<dim> unit_centre;
      for (unsigned int d = 0; d < dim; ++d)
        unit_centre[d] = 0.5;
      FEValues<dim>                    centre_values(mapping,
                                  fe,
                                  Quadrature<dim>(unit_centre),
                                  update_values | update_quadrature_points);
      std::vector<Tensor<1, dim>>      u(1);
      std::vector<IO::CellSample<dim>> samples;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            centre_values.reinit(cell);
            centre_values[FEValuesExtractors::Vector(0)].get_function_values(
              solution, u);
            samples.push_back({centre_values.quadrature_point(0) + u[0],
                               {q[cell->active_cell_index()]}});
          }
      IO::write_cell_table(context.run.output_directory +
                             "/von_mises_cells.csv",
                           {"von_mises"},
                           samples,
                           context.mpi_communicator);
    }



    template class SolidModel<2>;
    template class SolidModel<3>;
  } // namespace Solid
} // namespace Spheroid
