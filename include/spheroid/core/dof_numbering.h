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
   * and so on, each range ordered by block.  A monolithic ghosted vector
   * (and so DataOut and the transfer of solutions on it) needs one
   * contiguous range a rank; DoFRenumbering::component_wise on a
   * distributed mesh numbers the blocks globally instead, so that a rank
   * owns one range per block, which suits block vectors.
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
} // namespace Spheroid

#endif
