#ifndef spheroid_core_mumps_solver_h
#define spheroid_core_mumps_solver_h

#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <mpi.h>

#include <memory>
#include <string>
#include <vector>

namespace Spheroid
{
  /**
   * MUMPS called directly on a Trilinos matrix: the distributed rows go to
   * MUMPS as they are (assembled, distributed input), the right-hand side
   * and the solution through the first rank.  Unlike Amesos_Mumps, which
   * always factorises the whole matrix as unsymmetric, a symmetric matrix
   * is given by its lower triangle and factorised as L D L^T with
   * two-by-two pivots (MUMPS' SYM = 2, for indefinite matrices such as a
   * displacement-pressure tangent): half the factor, about a third of the
   * time.  The pattern is analysed once (and ordered by MUMPS or by a given
   * pivot order); factorise() then repeats only the numeric factorisation
   * for new values in the same pattern.
   */
  class MumpsSolver
  {
  public:
    /// @p symmetric: the matrices to come are symmetric (only their lower
    /// triangle is read).
    MumpsSolver(const MPI_Comm comm, const bool symmetric);

    ~MumpsSolver();

    MumpsSolver(const MumpsSolver &) = delete;
    MumpsSolver &
    operator=(const MumpsSolver &) = delete;

    /// Analyses the pattern of @p matrix; @p pivot_order (1-based
    /// positions, on the first rank; empty: MUMPS chooses) fixes the
    /// elimination order.
    void
    analyse(const dealii::TrilinosWrappers::SparseMatrix &matrix,
            const std::vector<int>                       &pivot_order);

    /// The numeric factorisation of @p matrix (the analysed pattern).
    void
    factorise(const dealii::TrilinosWrappers::SparseMatrix &matrix);

    /// x = A^-1 rhs with the last factors.
    void
    solve(dealii::TrilinosWrappers::MPI::Vector       &x,
          const dealii::TrilinosWrappers::MPI::Vector &rhs);

  private:
    /// Copies the matrix entries that MUMPS reads, in the analysed order.
    void
    copy_values(const dealii::TrilinosWrappers::SparseMatrix &matrix);

    /// Runs MUMPS' phase @p job; throws SolveFailure naming @p what on an
    /// error.
    void
    run(const int job, const std::string &what);

    /// MUMPS' own structure, kept out of this header so that codes using
    /// the library need no MUMPS headers.
    struct Instance;

    MPI_Comm                  comm;
    bool                      symmetric;
    bool                      analysed = false;
    std::unique_ptr<Instance> instance;

    std::vector<int>    rows, columns; ///< 1-based global indices
    std::vector<double> values;
    /// Which of the matrix's local entries, in its storage order, MUMPS
    /// reads (the lower triangle of a symmetric matrix).
    std::vector<bool> read_entry;
    std::vector<int>  pivot_order;

    /// The rows each rank owns, gathered on the first rank, and the dense
    /// right-hand side there.
    std::vector<int>    owned_counts, owned_offsets, owned_indices;
    std::vector<double> dense_rhs;
  };
} // namespace Spheroid

#endif
