#ifndef spheroid_fluid_stokes_solver_h
#define spheroid_fluid_stokes_solver_h

#include <deal.II/base/index_set.h>

#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <spheroid/core/dof_numbering.h>

#include <memory>
#include <vector>

namespace Spheroid
{
  namespace Fluid
  {
    /**
     * An iterative solver for the fluid's Stokes system
     *
     *   [ A  B^T ] [u]   [f]
     *   [ B   0  ] [p] = [g],
     *
     * assembled as one matrix (the same the direct solver factorises).
     * FGMRES runs on the system scaled to a unit diagonal (velocity rows and
     * columns by diag(A)^-1/2, pressure ones by diag(L)^-1/2, L below):
     * velocity and pressure differ by nine orders of magnitude in SI units,
     * and unscaled the Krylov method stalls near 1e-7.
     *
     * The preconditioner is block upper triangular, [A B^T; 0 S]^-1, with one
     * algebraic multigrid cycle (ML, with the velocity's constant modes) for
     * A^-1 and the scaled BFBt approximation of the Schur complement,
     *
     *   (B A^-1 B^T)^-1 ~ L^-1 (B D^-1 A D^-1 B^T) L^-1,  L = B D^-1 B^T,
     *
     * D = diag(A), each L^-1 one multigrid cycle.  D carries what a
     * viscosity-weighted pressure mass matrix misses: the elastic stiffness
     * H Q dt of the sample (seven orders of magnitude above the ambient
     * viscosity) and the plates' penalty forcing.
     *
     * The velocity's cycle works on A without the couplings between
     * velocity components (a third of its entries in 3D; each component's
     * block stays positive definite): its set-up and its cycles cost about a
     * third as much, for about as many outer iterations (the full A still
     * enters FGMRES and the BFBt).
     *
     * The blocks are copied out of the monolithic matrix at each solve; their
     * sparsity patterns are kept until reset().  Needs a pressure without
     * constraints (the discontinuous one), so that the pressure block is 0.
     */
    class StokesSolver
    {
    public:
      struct Report
      {
        bool         converged  = false;
        unsigned int iterations = 0;
        /// Scaled residual norm at the end, relative to the right-hand side.
        double relative_residual = 0;
      };

      /// @p tolerance: reduction of the scaled residual, relative to the
      /// scaled right-hand side; @p max_iterations: FGMRES iterations.
      StokesSolver(const double tolerance, const unsigned int max_iterations);

      /// Binds the solver to the block structure of the system: @p blocks
      /// has two, the velocity (block 0) and the pressure (block 1);
      /// @p constant_modes are those of the velocity
      /// (DoFTools::extract_constant_modes) for its multigrid.
      void
      reinit(const BlockNumbering                 &blocks,
             const std::vector<std::vector<bool>> &constant_modes,
             const MPI_Comm                        comm);

      /// Forgets the blocks' sparsity patterns (after a change of the
      /// matrix's pattern; reinit() does it too).
      void
      reset();

      /// Solves matrix x = rhs; @p x (owned) is also the initial guess.
      /// @p loose: to the square root of the tolerance (for an iterate
      /// that only has to tell which points the plates push).
      Report
      solve(const dealii::TrilinosWrappers::SparseMatrix &matrix,
            dealii::TrilinosWrappers::MPI::Vector        &x,
            const dealii::TrilinosWrappers::MPI::Vector  &rhs,
            const bool                                    loose = false);

      /// Applies the scaled system matrix (for the Krylov method).
      void
      vmult(dealii::TrilinosWrappers::MPI::Vector       &dst,
            const dealii::TrilinosWrappers::MPI::Vector &src) const;

      /// Applies the scaled preconditioner (for the Krylov method).
      void
      precondition(dealii::TrilinosWrappers::MPI::Vector       &dst,
                   const dealii::TrilinosWrappers::MPI::Vector &src) const;

    private:
      using Matrix = dealii::TrilinosWrappers::SparseMatrix;
      using Vector = dealii::TrilinosWrappers::MPI::Vector;

      void
      copy_blocks(const Matrix &matrix);
      void
      make_block_patterns(const Matrix &matrix);
      /// The pattern of velocity_multigrid_block (and component_of_column).
      void
      make_multigrid_pattern();
      /// velocity_multigrid_block from the (scaled) velocity block.
      void
      copy_multigrid_block();
      void
      build_preconditioner();
      /// z = (B A^-1 B^T)^-1 r, approximately.
      void
      apply_schur_inverse(Vector &z, const Vector &r) const;
      /// z = L^-1 r, approximately: one multigrid cycle.
      void
      apply_pressure_laplacian_inverse(Vector &z, const Vector &r) const;
      void
      split(const Vector &full, Vector &velocity, Vector &pressure) const;
      void
      join(const Vector &velocity, const Vector &pressure, Vector &full) const;

      double       tolerance;
      unsigned int max_iterations;

      BlockNumbering blocks;
      /// The locally owned DoFs of each block, in block numbering.
      dealii::IndexSet               velocity_owned, pressure_owned;
      std::vector<std::vector<bool>> constant_modes;
      MPI_Comm                       comm;
      /// Local indices in the full vector of the local velocity and
      /// pressure entries, in the blocks' order.
      std::vector<int> velocity_in_full, pressure_in_full;
      bool             patterns_made = false;

      const Matrix *system = nullptr;
      Matrix        velocity_block, gradient_block, divergence_block;
      Matrix        pressure_laplacian;
      /// The velocity block without the couplings between velocity
      /// components: what the multigrid cycle works on.
      Matrix velocity_multigrid_block;
      /// The velocity component of each local column of velocity_block.
      std::vector<unsigned int> component_of_column;
      Vector                    inverse_velocity_diagonal;
      /// Diagonal scaling of the full system.
      Vector scaling;

      dealii::TrilinosWrappers::PreconditionAMG velocity_multigrid;
      dealii::TrilinosWrappers::PreconditionAMG pressure_multigrid;

      mutable Vector velocity_tmp, velocity_tmp2, pressure_tmp, pressure_tmp2;
      mutable Vector full_tmp;
    };
  } // namespace Fluid
} // namespace Spheroid

#endif
