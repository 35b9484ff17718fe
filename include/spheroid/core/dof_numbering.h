#ifndef spheroid_core_dof_numbering_h
#define spheroid_core_dof_numbering_h

#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_handler.h>

#include <vector>

namespace Spheroid
{
  /**
   * Numbers the DoFs block by block within each rank, and each rank's DoFs
   * as one contiguous range: rank 0 owns [0, n_0), rank 1 [n_0, n_0 + n_1),
   * and so on, each range ordered by block.  deal.II's ghosted vectors (and
   * so DataOut and the transfer of solutions) need one contiguous range a
   * rank; DoFRenumbering::component_wise on a distributed mesh numbers the
   * blocks globally instead, so that a rank owns one range per block.
   *
   * @p block_of_component maps each vector component to its block; empty:
   * one block per component.  On one rank the result is that of
   * DoFRenumbering::component_wise.
   */
  template <int dim>
  void
  renumber_by_block_within_each_rank(
    dealii::DoFHandler<dim>         &dof_handler,
    const std::vector<unsigned int> &block_of_component = {});

  /**
   * The block structure of a system numbered by
   * renumber_by_block_within_each_rank(): maps between the global DoF
   * index of the whole system and the index within its block, where each
   * block is numbered on its own, rank by rank (as a block vector of
   * deal.II would number it).  Made once at DoF set-up; solvers that work
   * on blocks take it from there instead of reading it out of a matrix.
   */
  class BlockNumbering
  {
  public:
    BlockNumbering() = default;

    /// From the locally owned DoFs of this rank and the number of them in
    /// each block (in the order of the blocks); collective over @p comm.
    BlockNumbering(const dealii::IndexSet &locally_owned,
                   const std::vector<dealii::types::global_dof_index>
                                 &n_locally_owned_per_block,
                   const MPI_Comm comm);

    unsigned int
    n_blocks() const
    {
      return block_sizes.size();
    }

    /// Number of DoFs of @p block over all ranks.
    dealii::types::global_dof_index
    block_size(const unsigned int block) const
    {
      return block_sizes[block];
    }

    /// The DoFs of @p block that this rank owns, in block numbering.
    dealii::IndexSet
    locally_owned_in_block(const unsigned int block) const;

    /// The block of the DoF of global index @p global (any rank's).
    unsigned int
    block_of(const dealii::types::global_dof_index global) const;

    /// The index within its block of the DoF of global index @p global.
    dealii::types::global_dof_index
    index_in_block(const dealii::types::global_dof_index global) const;

    /// The global index of the DoF of index @p index in @p block.
    dealii::types::global_dof_index
    global_index(const unsigned int                    block,
                 const dealii::types::global_dof_index index) const;

  private:
    /// The rank that owns the DoF of global index @p global.
    unsigned int
    owner_of(const dealii::types::global_dof_index global) const;

    unsigned int                                 this_rank = 0;
    std::vector<dealii::types::global_dof_index> block_sizes;
    /// first_of_rank[r]: the first global index that rank r owns (one more
    /// entry: the number of DoFs).
    std::vector<dealii::types::global_dof_index> first_of_rank;
    /// start_in_rank[r][b]: where block b starts within rank r's range
    /// (one more entry: the size of the range).
    std::vector<std::vector<dealii::types::global_dof_index>> start_in_rank;
    /// first_in_block[r][b]: the block index of rank r's first DoF of b.
    std::vector<std::vector<dealii::types::global_dof_index>> first_in_block;
  };
} // namespace Spheroid

#endif
