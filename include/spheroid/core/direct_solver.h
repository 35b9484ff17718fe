#ifndef spheroid_core_direct_solver_h
#define spheroid_core_direct_solver_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <spheroid/core/mumps_solver.h>

#include <Amesos_BaseSolver.h>
#include <Epetra_LinearProblem.h>

#include <memory>
#include <string>
#include <vector>

namespace Spheroid
{
  /**
   * A parallel sparse direct solver (MUMPS or KLU) bound to one matrix and
   * one pair of vectors.  The sparsity pattern of a model's matrix is fixed
   * between mesh changes, so the ordering and the symbolic factorisation
   * are done at the first solve and kept; later solves repeat only the
   * numeric factorisation.  Call reset() when the pattern changes.  MUMPS
   * runs through Trilinos Amesos, or directly (MumpsSolver) for a model
   * whose matrices are symmetric, which Amesos_Mumps cannot exploit.
   */
  class DirectSolver
  {
  public:
    /// @p solver_name: "Amesos_Mumps" or "Amesos_Klu"; @p entry names the
    /// parameter that chose it, for the error message.  With
    /// @p metis_ordering MUMPS factorises in the nested-dissection order
    /// that METIS computes from the matrix graph (gathered on rank 0),
    /// instead of the ordering it chooses itself (Debian's MUMPS has PORD,
    /// AMD, AMF and QAMD).  @p symmetric: every matrix to be solved is
    /// symmetric, and MUMPS factorises it as L D L^T.
    DirectSolver(const std::string &solver_name,
                 const std::string &entry,
                 const bool         metis_ordering = false,
                 const bool         symmetric      = false);

    /// Declares "Direct solver ordering" (automatic | metis) in the current
    /// subsection of @p prm, for a model whose direct solver takes it.
    static void
    declare_ordering_parameter(dealii::ParameterHandler &prm);

    /// Solves matrix x = rhs (owned vectors).  With @p refactorise = false
    /// the factors of the last call are used again (same matrix, same
    /// vectors, new right-hand side).
    void
    solve(const dealii::TrilinosWrappers::SparseMatrix &matrix,
          dealii::TrilinosWrappers::MPI::Vector        &x,
          const dealii::TrilinosWrappers::MPI::Vector  &rhs,
          const bool                                    refactorise = true);

    /// Forgets the factorisation (after a change of the sparsity pattern).
    void
    reset();

  private:
    /// The pivot order for MUMPS (ICNTL(7) = 1) from METIS_NodeND, on
    /// rank 0; MUMPS keeps a pointer to it.
    void
    compute_metis_ordering(
      const dealii::TrilinosWrappers::SparseMatrix &matrix);

    std::string                           solver_name;
    std::string                           entry;
    bool                                  metis_ordering;
    bool                                  symmetric;
    std::unique_ptr<MumpsSolver>          mumps;
    std::vector<int>                      pivot_order;
    std::unique_ptr<Epetra_LinearProblem> problem;
    std::unique_ptr<Amesos_BaseSolver>    solver;
    /// The objects the solver was bound to.
    const void *bound_matrix = nullptr;
    const void *bound_x      = nullptr;
    const void *bound_rhs    = nullptr;
    bool        factorised   = false;
  };
} // namespace Spheroid

#endif
