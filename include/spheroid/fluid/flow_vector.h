#ifndef spheroid_fluid_flow_vector_h
#define spheroid_fluid_flow_vector_h

#include <deal.II/lac/trilinos_block_sparse_matrix.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>

namespace Spheroid
{
  namespace Fluid
  {
    /// Velocity and pressure, in the blocks of StokesProblem's layout.
    using FlowVector = dealii::TrilinosWrappers::MPI::BlockVector;
    using FlowMatrix = dealii::TrilinosWrappers::BlockSparseMatrix;
  } // namespace Fluid
} // namespace Spheroid

#endif
