#include <deal.II/base/exceptions.h>

#include <spheroid/core/direct_solver.h>

#include <Amesos.h>

namespace Spheroid
{
  using namespace dealii;

  DirectSolver::DirectSolver(const std::string &solver_name,
                             const std::string &entry)
    : solver_name(solver_name)
    , entry(entry)
  {}



  void
  DirectSolver::reset()
  {
    solver.reset();
    problem.reset();
    bound_matrix = bound_x = bound_rhs = nullptr;
    factorised                         = false;
  }



  void
  DirectSolver::solve(const TrilinosWrappers::SparseMatrix &matrix,
                      TrilinosWrappers::MPI::Vector        &x,
                      const TrilinosWrappers::MPI::Vector  &rhs,
                      const bool                            refactorise)
  {
    if (bound_matrix != &matrix || bound_x != &x || bound_rhs != &rhs)
      reset();
    if (!solver)
      {
        problem = std::make_unique<Epetra_LinearProblem>(
          const_cast<Epetra_CrsMatrix *>(&matrix.trilinos_matrix()),
          &x.trilinos_vector(),
          const_cast<Epetra_MultiVector *>(
            static_cast<const Epetra_MultiVector *>(&rhs.trilinos_vector())));
        Amesos factory;
        solver.reset(factory.Create(solver_name.c_str(), *problem));
        AssertThrow(solver != nullptr,
                    ExcMessage(entry + ": " + solver_name +
                               " is not available in this Trilinos."));
        AssertThrow(solver->SymbolicFactorization() == 0,
                    ExcMessage("Symbolic factorisation failed."));
        bound_matrix = &matrix;
        bound_x      = &x;
        bound_rhs    = &rhs;
      }
    if (refactorise || !factorised)
      {
        AssertThrow(solver->NumericFactorization() == 0,
                    ExcMessage("Numeric factorisation failed (singular "
                               "matrix?)."));
        factorised = true;
      }
    AssertThrow(solver->Solve() == 0, ExcMessage("Direct solve failed."));
  }
} // namespace Spheroid
