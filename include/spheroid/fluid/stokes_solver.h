#ifndef spheroid_fluid_stokes_solver_h
#define spheroid_fluid_stokes_solver_h

#include <deal.II/base/index_set.h>

#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <spheroid/fluid/flow_vector.h>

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
     * Works on the velocity and pressure blocks of StokesProblem's
     * layout; copies of the blocks are scaled in place.  Needs a pressure
     * without constraints (the discontinuous one), so that the pressure
     * block is 0.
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

      /// Binds the solver to the layout of the system: the locally owned
      /// DoFs of the velocity (block 0) and the pressure (block 1), and the
      /// velocity's @p constant_modes (DoFTools::extract_constant_modes)
      /// for its multigrid.  Forgets the patterns of the last mesh.
      void
      reinit(const dealii::IndexSet               &velocity_owned,
             const dealii::IndexSet               &pressure_owned,
             const std::vector<std::vector<bool>> &constant_modes,
             const MPI_Comm                        comm);

      /// Solves matrix x = rhs; @p x (owned) is also the initial guess.
      /// @p loose: to the square root of the tolerance (for an iterate
      /// that only has to tell which points the plates push).
      Report
      solve(const FlowMatrix &matrix,
            FlowVector       &x,
            const FlowVector &rhs,
            const bool        loose = false);

      /// Applies the scaled system matrix (for the Krylov method).
      void
      vmult(FlowVector &dst, const FlowVector &src) const;

      /// Applies the scaled preconditioner (for the Krylov method).
      void
      precondition(FlowVector &dst, const FlowVector &src) const;

    private:
      using Matrix = dealii::TrilinosWrappers::SparseMatrix;
      using Vector = dealii::TrilinosWrappers::MPI::Vector;

      /// Copies the system's blocks; true if their pattern is new.
      void
      copy_blocks(const FlowMatrix &matrix);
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
      double tolerance;
      unsigned int max_iterations;

      /// The locally owned DoFs of each block.
      dealii::IndexSet               velocity_owned, pressure_owned;
      std::vector<std::vector<bool>> constant_modes;
      MPI_Comm                       comm;
      bool                           patterns_made = false;

      const FlowMatrix *system = nullptr;
      Matrix            velocity_block, gradient_block, divergence_block;
      Matrix            pressure_laplacian;
      /// The velocity block without the couplings between velocity
      /// components: what the multigrid cycle works on.
      Matrix velocity_multigrid_block;
      /// The velocity component of each local column of velocity_block.
      std::vector<unsigned int> component_of_column;
      Vector                    inverse_velocity_diagonal;
      /// Diagonal scaling of the full system.
      FlowVector scaling;

      dealii::TrilinosWrappers::PreconditionAMG velocity_multigrid;
      dealii::TrilinosWrappers::PreconditionAMG pressure_multigrid;

      mutable Vector velocity_tmp, velocity_tmp2, pressure_tmp, pressure_tmp2;
      mutable FlowVector full_tmp;
    };
  } // namespace Fluid
} // namespace Spheroid

#endif
