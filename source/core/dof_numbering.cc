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



  BlockNumbering::BlockNumbering(
    const IndexSet                             &locally_owned,
    const std::vector<types::global_dof_index> &n_locally_owned_per_block,
    const MPI_Comm                              comm)
    : this_rank(Utilities::MPI::this_mpi_process(comm))
  {
    AssertThrow(locally_owned.is_contiguous(),
                ExcMessage("BlockNumbering needs the DoFs of each rank "
                           "numbered as one range (see "
                           "renumber_by_block_within_each_rank)."));
    const unsigned int n_blocks = n_locally_owned_per_block.size();
    AssertDimension(std::accumulate(n_locally_owned_per_block.begin(),
                                    n_locally_owned_per_block.end(),
                                    types::global_dof_index(0)),
                    locally_owned.n_elements());
    const types::global_dof_index first =
      locally_owned.n_elements() > 0 ? locally_owned.nth_index_in_set(0) : 0;
    const std::vector<std::vector<types::global_dof_index>> per_block =
      Utilities::MPI::all_gather(comm, n_locally_owned_per_block);
    const std::vector<types::global_dof_index> firsts =
      Utilities::MPI::all_gather(comm, first);
    const unsigned int n_ranks = per_block.size();

    block_sizes.assign(n_blocks, 0);
    first_of_rank.resize(n_ranks + 1);
    start_in_rank.resize(n_ranks);
    first_in_block.resize(n_ranks);
    types::global_dof_index next = 0;
    for (unsigned int r = 0; r < n_ranks; ++r)
      {
        // A rank without DoFs reports 0 as its first index.
        first_of_rank[r] = next;
        start_in_rank[r].resize(n_blocks + 1);
        first_in_block[r].resize(n_blocks);
        types::global_dof_index in_rank = 0;
        for (unsigned int b = 0; b < n_blocks; ++b)
          {
            start_in_rank[r][b]  = in_rank;
            first_in_block[r][b] = block_sizes[b];
            in_rank += per_block[r][b];
            block_sizes[b] += per_block[r][b];
          }
        start_in_rank[r][n_blocks] = in_rank;
        Assert(in_rank == 0 || firsts[r] == next, ExcInternalError());
        next += in_rank;
      }
    first_of_rank[n_ranks] = next;
    AssertDimension(next, locally_owned.size());
  }



  IndexSet
  BlockNumbering::locally_owned_in_block(const unsigned int block) const
  {
    IndexSet                      set(block_sizes[block]);
    const types::global_dof_index begin = first_in_block[this_rank][block];
    set.add_range(begin,
                  begin + start_in_rank[this_rank][block + 1] -
                    start_in_rank[this_rank][block]);
    set.compress();
    return set;
  }



  unsigned int
  BlockNumbering::owner_of(const types::global_dof_index global) const
  {
    AssertIndexRange(global, first_of_rank.back());
    // The last rank whose range starts at or before global (ranks without
    // DoFs share their start with the next one).
    return std::upper_bound(first_of_rank.begin(),
                            first_of_rank.end() - 1,
                            global) -
           first_of_rank.begin() - 1;
  }



  unsigned int
  BlockNumbering::block_of(const types::global_dof_index global) const
  {
    const unsigned int            r      = owner_of(global);
    const types::global_dof_index offset = global - first_of_rank[r];
    const std::vector<types::global_dof_index> &starts = start_in_rank[r];
    return std::upper_bound(starts.begin(), starts.end() - 1, offset) -
           starts.begin() - 1;
  }



  types::global_dof_index
  BlockNumbering::index_in_block(const types::global_dof_index global) const
  {
    const unsigned int r = owner_of(global);
    const unsigned int b = block_of(global);
    return first_in_block[r][b] + global - first_of_rank[r] -
           start_in_rank[r][b];
  }



  types::global_dof_index
  BlockNumbering::global_index(const unsigned int            block,
                               const types::global_dof_index index) const
  {
    AssertIndexRange(index, block_sizes[block]);
    // The last rank whose part of the block starts at or before index.
    unsigned int r = first_in_block.size() - 1;
    while (first_in_block[r][block] > index ||
           start_in_rank[r][block + 1] == start_in_rank[r][block])
      --r;
    return first_of_rank[r] + start_in_rank[r][block] + index -
           first_in_block[r][block];
  }



  template void
  renumber_by_block_within_each_rank(DoFHandler<2> &,
                                     const std::vector<unsigned int> &);
  template void
  renumber_by_block_within_each_rank(DoFHandler<3> &,
                                     const std::vector<unsigned int> &);
} // namespace Spheroid
