// The fluid's checkpoints: the level set, the tensor fields and the flow go
// with the mesh through SolutionTransfer; the plates' remembered contact set
// (points of this rank's part of the surface) and a few numbers as bytes.

#include <deal.II/base/utilities.h>

#include <spheroid/fluid/fluid_model.h>

#include <boost/serialization/array_wrapper.hpp>
#include <boost/serialization/vector.hpp>

namespace Spheroid
{
  namespace Fluid
  {
    using namespace dealii;

    namespace
    {
      /// What the accepted state holds besides the fields on the mesh.
      template <int dim>
      struct FluidRankState
      {
        double       initial_volume = 0;
        unsigned int base_level     = 0;
        bool         first_set_held = false;
        /// The remembered contact set of the upper (0) and lower (1) plate.
        std::array<std::vector<Point<dim>>, 2> contact_points;
        std::array<std::vector<bool>, 2>       contact_pushed;

        template <class Archive>
        void
        serialize(Archive &archive, const unsigned int)
        {
          archive &initial_volume &base_level &first_set_held;
          for (unsigned int k = 0; k < 2; ++k)
            archive &contact_points[k] & contact_pushed[k];
        }
      };

      /// Restores @p fields (ghosted) of @p dof_handler from the data that
      /// the next SolutionTransfer attached to the loaded mesh, in order.
      template <int dim, typename VectorType>
      void
      deserialize_fields(const DoFHandler<dim>           &dof_handler,
                         const IndexSet                  &owned,
                         const std::vector<VectorType *> &fields,
                         const MPI_Comm                   comm)
      {
        std::vector<VectorType> values(fields.size(), VectorType(owned, comm));
        std::vector<VectorType *> targets;
        for (VectorType &v : values)
          targets.push_back(&v);
        parallel::distributed::SolutionTransfer<dim, VectorType> transfer(
          dof_handler);
        transfer.deserialize(targets);
        for (unsigned int k = 0; k < fields.size(); ++k)
          *fields[k] = values[k];
      }
    } // namespace



    template <int dim>
    void
    FluidModel<dim>::attach_checkpoint_data()
    {
      const std::vector<Vector *> scalars = fields.all();
      scalar_checkpoint_transfer =
        std::make_unique<parallel::distributed::SolutionTransfer<dim, Vector>>(
          scalar_space.dof_handler());
      scalar_checkpoint_transfer->prepare_for_serialization(
        std::vector<const Vector *>(scalars.begin(), scalars.end()));
      flow.prepare_for_serialization();
    }



    template <int dim>
    std::string
    FluidModel<dim>::detach_checkpoint_data()
    {
      scalar_checkpoint_transfer.reset();
      flow.release_transfer();
      FluidRankState<dim> state;
      state.initial_volume                      = interface.get_target_volume();
      state.base_level                          = base_level;
      state.first_set_held                      = flow.first_set_held();
      const Contact::ActiveSet<dim> &active_set = flow.active_set();
      for (unsigned int k = 0; k < 2; ++k)
        {
          state.contact_points[k] = active_set.memory()[k].stored_points();
          state.contact_pushed[k] = active_set.memory()[k].stored_pushed();
        }
      const std::vector<char> bytes = Utilities::pack(state, false);
      return std::string(bytes.begin(), bytes.end());
    }



    template <int dim>
    void
    FluidModel<dim>::resume(const std::string &rank_state)
    {
      const FluidRankState<dim> state = Utilities::unpack<FluidRankState<dim>>(
        std::vector<char>(rank_state.begin(), rank_state.end()), false);
      base_level = state.base_level;
      setup_spaces();
      law.set_time_step(context.run.time_step);

      // The same order as in attach_checkpoint_data().
      deserialize_fields(scalar_space.dof_handler(),
                         scalar_space.owned(),
                         fields.all(),
                         context.mpi_communicator);
      flow.deserialize();

      interface.set_target_volume(state.initial_volume);
      flow.set_first_set_held(state.first_set_held);
      Contact::ActiveSet<dim> &active_set = flow.active_set();
      for (unsigned int k = 0; k < 2; ++k)
        active_set.memory()[k].remember(state.contact_points[k],
                                        state.contact_pushed[k]);
      context.pcout << "fluid model: "
                    << context.triangulation.n_global_active_cells()
                    << " cells, " << flow.dof_handler().n_dofs()
                    << " flow DoFs, resumed from the checkpoint" << std::endl;
    }



    template class FluidModel<2>;
    template class FluidModel<3>;
  } // namespace Fluid
} // namespace Spheroid
