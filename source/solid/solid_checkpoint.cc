// The solid's checkpoints: the displacement-pressure vectors go with the
// mesh through SolutionTransfer, the history of the quadrature points
// through CellDataTransfer (one flat vector a cell), the rest of the state
// (a few numbers) as bytes.

#include <deal.II/base/utilities.h>
#include <deal.II/distributed/cell_data_transfer.templates.h>

#include <spheroid/solid/solid_model.h>

namespace Spheroid
{
  namespace Solid
  {
    using namespace dealii;

    namespace
    {
      /// The scalars of the accepted state that no vector holds.
      struct SolidScalars
      {
        double previous_step_length   = 0;
        double previous_approach_rate = 0;
        double initial_volume         = 0;

        template <class Archive>
        void
        serialize(Archive &archive, const unsigned int)
        {
          archive &previous_step_length &previous_approach_rate &initial_volume;
        }
      };
    } // namespace



    template <int dim>
    void
    SolidModel<dim>::attach_checkpoint_data()
    {
      // A resumed run has no factors: the uninterrupted one forgets its
      // own, so that both take the same iterations from here on.
      factors_carry_over = false;

      // The accepted state: the current iterate equals old_solution.
      solution_transfer =
        std::make_unique<parallel::distributed::SolutionTransfer<dim, Vector>>(
          dof_handler);
      solution_transfer->prepare_for_serialization(
        std::vector<const Vector *>{&old_solution, &older_solution});

      // Per cell: each quadrature point's branch tensors and C^-1, then, on
      // the surface, each point's anchor and whether it has one.
      packed_history.assign(context.triangulation.n_active_cells(), {});
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            std::vector<double> &data =
              packed_history[cell->active_cell_index()];
            for (const auto &point : history.get_data(cell))
              {
                for (const auto &tensor : point->state.internal_tensors)
                  for (unsigned int c = 0; c < tensor.n_independent_components;
                       ++c)
                    data.push_back(tensor.access_raw_entry(c));
                const auto &c_inverse = point->state.inverse_right_cauchy_green;
                for (unsigned int c = 0; c < c_inverse.n_independent_components;
                     ++c)
                  data.push_back(c_inverse.access_raw_entry(c));
              }
            if (cell->at_boundary())
              for (const auto &point : surface_history.get_data(cell))
                {
                  for (unsigned int d = 0; d < dim; ++d)
                    data.push_back(point->anchor[d]);
                  data.push_back(point->has_anchor ? 1 : 0);
                }
          }
      history_transfer = std::make_unique<
        parallel::distributed::
          CellDataTransfer<dim, dim, std::vector<std::vector<double>>>>(
        context.triangulation, /*transfer_variable_size_data=*/true);
      history_transfer->prepare_for_serialization(packed_history);
    }



    template <int dim>
    std::string
    SolidModel<dim>::detach_checkpoint_data()
    {
      solution_transfer.reset();
      history_transfer.reset();
      packed_history.clear();
      const std::vector<char> bytes =
        Utilities::pack(SolidScalars{previous_step_length,
                                     previous_approach_rate,
                                     initial_volume},
                        false);
      return std::string(bytes.begin(), bytes.end());
    }



    template <int dim>
    void
    SolidModel<dim>::resume(const std::string &rank_state)
    {
      setup_system();
      factors_carry_over = false;

      // The same order as in attach_checkpoint_data().
      Vector old_owned(locally_owned_dofs, context.mpi_communicator);
      Vector older_owned(locally_owned_dofs, context.mpi_communicator);
      {
        parallel::distributed::SolutionTransfer<dim, Vector> transfer(
          dof_handler);
        std::vector<Vector *> targets = {&old_owned, &older_owned};
        transfer.deserialize(targets);
      }
      old_solution   = old_owned;
      older_solution = older_owned;
      set_solution(old_owned);

      std::vector<std::vector<double>> data(
        context.triangulation.n_active_cells());
      {
        parallel::distributed::
          CellDataTransfer<dim, dim, std::vector<std::vector<double>>>
            transfer(context.triangulation, true);
        transfer.deserialize(data);
      }
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const std::vector<double> &values = data[cell->active_cell_index()];
            unsigned int               k      = 0;
            for (const auto &point : history.get_data(cell))
              {
                for (auto &tensor : point->state.internal_tensors)
                  for (unsigned int c = 0; c < tensor.n_independent_components;
                       ++c)
                    tensor.access_raw_entry(c) = values.at(k++);
                auto &c_inverse = point->state.inverse_right_cauchy_green;
                for (unsigned int c = 0; c < c_inverse.n_independent_components;
                     ++c)
                  c_inverse.access_raw_entry(c) = values.at(k++);
              }
            if (cell->at_boundary())
              for (const auto &point : surface_history.get_data(cell))
                {
                  for (unsigned int d = 0; d < dim; ++d)
                    point->anchor[d] = values.at(k++);
                  point->has_anchor = (values.at(k++) != 0);
                }
            AssertThrow(k == values.size(),
                        ExcMessage("Resume computation: the checkpoint's "
                                   "history does not fit this model's "
                                   "quadrature; it was written with other "
                                   "Solid solver settings."));
          }

      const SolidScalars scalars = Utilities::unpack<SolidScalars>(
        std::vector<char>(rank_state.begin(), rank_state.end()), false);
      previous_step_length   = scalars.previous_step_length;
      previous_approach_rate = scalars.previous_approach_rate;
      initial_volume         = scalars.initial_volume;
      // The measures of the accepted state, as after the step that made it.
      assemble(false);
    }



    template class SolidModel<2>;
    template class SolidModel<3>;
  } // namespace Solid
} // namespace Spheroid

// deal.II instantiates CellDataTransfer for Vector types only; the history
// is a variable number of doubles a cell.
template class dealii::parallel::distributed::
  CellDataTransfer<2, 2, std::vector<std::vector<double>>>;
template class dealii::parallel::distributed::
  CellDataTransfer<3, 3, std::vector<std::vector<double>>>;
