#include <deal.II/base/exceptions.h>
#include <deal.II/dofs/dof_renumbering.h>

#include <spheroid/core/dof_numbering.h>

#include <algorithm>
#include <numeric>

namespace Spheroid
{
  using namespace dealii;

  template <int dim>
  void
  renumber_by_block_within_each_rank(
    DoFHandler<dim>                 &dof_handler,
    const std::vector<unsigned int> &block_of_component)
  {
    // component_wise orders the DoFs by block globally, and within a
    // block by rank; keeping that order within each rank's own range gives
    // each rank its DoFs block by block.
    DoFRenumbering::component_wise(dof_handler, block_of_component);
    const IndexSet owned = dof_handler.locally_owned_dofs();
    const MPI_Comm comm  = dof_handler.get_communicator();
    const std::vector<types::global_dof_index> n_owned_of_rank =
      Utilities::MPI::all_gather(comm, owned.n_elements());
    const types::global_dof_index first =
      std::accumulate(n_owned_of_rank.begin(),
                      n_owned_of_rank.begin() +
                        Utilities::MPI::this_mpi_process(comm),
                      types::global_dof_index(0));
    // The ascending order of an IndexSet is the block order here.
    std::vector<types::global_dof_index> new_numbers(owned.n_elements());
    std::iota(new_numbers.begin(), new_numbers.end(), first);
    dof_handler.renumber_dofs(new_numbers);
    Assert(dof_handler.locally_owned_dofs().is_contiguous(),
           ExcInternalError());
  }



  template void
  renumber_by_block_within_each_rank(DoFHandler<2> &,
                                     const std::vector<unsigned int> &);
  template void
  renumber_by_block_within_each_rank(DoFHandler<3> &,
                                     const std::vector<unsigned int> &);
} // namespace Spheroid
