// Checks Spheroid::MumpsSolver, MUMPS called directly on a distributed
// Trilinos matrix (1 and 2 ranks), and DirectSolver's use of it, on the
// saddle-point matrix [K I; I 0] of n = 2 m = 400 rows (K tridiagonal
// 2, -1): symmetric, indefinite, with a zero diagonal block that needs
// MUMPS' two-by-two pivots:
//  - the symmetric L D L^T (only the lower triangle read) and the general
//    L U solve M x = M x* to 1e-12 of |x*|;
//  - a refactorisation with new values (M scaled by 4) in the same pattern
//    gives x* / 4, a back-substitution with the old factors another
//    right-hand side;
//  - an unsymmetric variant (the upper coupling 2 I) with the general
//    solver;
//  - DirectSolver with symmetric = true gives the same solution as with
//    Amesos_Mumps through Amesos (symmetric = false) to 1e-12;
//  - a singular matrix (one row and column zero) throws SolveFailure naming
//    MUMPS and the singular matrix; a changed pattern is refused.

#include <deal.II/base/index_set.h>
#include <deal.II/base/logstream.h>
#include <deal.II/base/mpi.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>
#include <deal.II/lac/trilinos_vector.h>

#include <spheroid/core/direct_solver.h>
#include <spheroid/core/mumps_solver.h>
#include <spheroid/core/solve_failure.h>

#include <fstream>
#include <string>

#include "check_tools.h"

using namespace dealii;
using Spheroid::DirectSolver;
using Spheroid::MumpsSolver;
using Spheroid::SolveFailure;
using UnitTest::check;

namespace
{
  const unsigned int m = 200, n = 2 * m;

  IndexSet
  owned_rows()
  {
    return Utilities::create_evenly_distributed_partitioning(
      Utilities::MPI::this_mpi_process(MPI_COMM_WORLD),
      Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD),
      n);
  }

  /// [K c I; I 0] with K = tridiag(-1, 2, -1); c = 1 is symmetric.  With
  /// @p extra_entry one more (zero) entry in the pattern.
  void
  make_matrix(TrilinosWrappers::SparseMatrix &matrix,
              const double                    upper_coupling,
              const bool                      extra_entry = false)
  {
    const IndexSet                    owned = owned_rows();
    TrilinosWrappers::SparsityPattern pattern(owned, MPI_COMM_WORLD);
    for (const auto row : owned)
      {
        if (row < m)
          {
            pattern.add(row, row);
            if (row > 0)
              pattern.add(row, row - 1);
            if (row + 1 < m)
              pattern.add(row, row + 1);
            pattern.add(row, row + m);
            if (extra_entry && row + 2 < m)
              pattern.add(row, row + 2);
          }
        else
          pattern.add(row, row - m);
      }
    pattern.compress();
    matrix.reinit(pattern);
    for (const auto row : owned)
      if (row < m)
        {
          matrix.set(row, row, 2.);
          if (row > 0)
            matrix.set(row, row - 1, -1.);
          if (row + 1 < m)
            matrix.set(row, row + 1, -1.);
          matrix.set(row, row + m, upper_coupling);
        }
      else
        matrix.set(row, row - m, 1.);
    matrix.compress(VectorOperation::insert);
  }

  TrilinosWrappers::MPI::Vector
  exact_solution()
  {
    TrilinosWrappers::MPI::Vector x(owned_rows(), MPI_COMM_WORLD);
    for (const auto i : owned_rows())
      x[i] = 1. + std::sin(0.1 * i);
    x.compress(VectorOperation::insert);
    return x;
  }

  /// |x - reference|_inf / |reference|_inf.
  double
  relative_error(const TrilinosWrappers::MPI::Vector &x,
                 const TrilinosWrappers::MPI::Vector &reference,
                 const double                         factor = 1)
  {
    TrilinosWrappers::MPI::Vector difference(reference);
    difference *= factor;
    difference -= x;
    return difference.linfty_norm() / (factor * reference.linfty_norm());
  }

  void
  check_solver(const bool symmetric)
  {
    deallog << (symmetric ? "symmetric (L D L^T)" : "general (L U)")
            << std::endl;
    TrilinosWrappers::SparseMatrix matrix;
    make_matrix(matrix, 1.);
    const TrilinosWrappers::MPI::Vector x_star = exact_solution();
    TrilinosWrappers::MPI::Vector       rhs(x_star), x(x_star);
    matrix.vmult(rhs, x_star);

    MumpsSolver solver(MPI_COMM_WORLD, symmetric);
    solver.analyse(matrix, {});
    solver.factorise(matrix);
    x = 0;
    solver.solve(x, rhs);
    check("  M x = M x*", relative_error(x, x_star), 1e-12);

    matrix *= 4.;
    solver.factorise(matrix);
    solver.solve(x, rhs);
    check("  refactorised 4 M: x* / 4", relative_error(x, x_star, 0.25), 1e-12);
    TrilinosWrappers::MPI::Vector rhs_2(rhs);
    rhs_2 *= 3.;
    solver.solve(x, rhs_2);
    check("  the same factors, 3 times the right-hand side: 3 x* / 4",
          relative_error(x, x_star, 0.75),
          1e-12);
  }

  void
  check_unsymmetric()
  {
    deallog << "unsymmetric matrix, general solver" << std::endl;
    TrilinosWrappers::SparseMatrix matrix;
    make_matrix(matrix, 2.);
    const TrilinosWrappers::MPI::Vector x_star = exact_solution();
    TrilinosWrappers::MPI::Vector       rhs(x_star), x(x_star);
    matrix.vmult(rhs, x_star);
    MumpsSolver solver(MPI_COMM_WORLD, false);
    solver.analyse(matrix, {});
    solver.factorise(matrix);
    solver.solve(x, rhs);
    check("  M x = M x*", relative_error(x, x_star), 1e-12);
  }

  void
  check_direct_solver()
  {
    deallog << "DirectSolver" << std::endl;
    TrilinosWrappers::SparseMatrix matrix;
    make_matrix(matrix, 1.);
    const TrilinosWrappers::MPI::Vector x_star = exact_solution();
    TrilinosWrappers::MPI::Vector       rhs(x_star), x_direct(x_star),
      x_amesos(x_star);
    matrix.vmult(rhs, x_star);
    DirectSolver direct("Amesos_Mumps", "test", false, true);
    DirectSolver amesos("Amesos_Mumps", "test", false, false);
    direct.solve(matrix, x_direct, rhs);
    amesos.solve(matrix, x_amesos, rhs);
    check("  symmetric MUMPS against Amesos_Mumps",
          relative_error(x_direct, x_amesos),
          1e-12);
  }

  void
  check_errors()
  {
    deallog << "errors" << std::endl;
    {
      TrilinosWrappers::SparseMatrix matrix;
      make_matrix(matrix, 1.);
      // Row and column m + 5 zero: structurally present, numerically
      // singular.
      const unsigned int zero = m + 5;
      if (owned_rows().is_element(zero))
        matrix.set(zero, zero - m, 0.);
      if (owned_rows().is_element(zero - m))
        matrix.set(zero - m, zero, 0.);
      matrix.compress(VectorOperation::insert);
      TrilinosWrappers::MPI::Vector x = exact_solution(), rhs = x;
      MumpsSolver                   solver(MPI_COMM_WORLD, true);
      std::string                   message;
      try
        {
          solver.analyse(matrix, {});
          solver.factorise(matrix);
          solver.solve(x, rhs);
        }
      catch (const SolveFailure &failure)
        {
          message = failure.what();
        }
      check("  singular matrix: SolveFailure naming MUMPS and the singular "
            "matrix",
            message.find("MUMPS") != std::string::npos &&
              message.find("singular") != std::string::npos,
            message);
    }
    {
      TrilinosWrappers::SparseMatrix matrix, other;
      make_matrix(matrix, 1.);
      make_matrix(other, 1., true);
      MumpsSolver solver(MPI_COMM_WORLD, true);
      solver.analyse(matrix, {});
      bool refused = false;
      try
        {
          solver.factorise(other);
        }
      catch (const std::exception &error)
        {
          refused = std::string(error.what()).find("pattern changed") !=
                    std::string::npos;
        }
      check("  another pattern refused",
            Utilities::MPI::min(refused ? 1 : 0, MPI_COMM_WORLD) == 1);
    }
  }
} // namespace



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                    logfile;
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    {
      logfile.open("output");
      deallog.attach(logfile);
    }
  deallog.depth_console(0);

  check_solver(true);
  check_solver(false);
  check_unsymmetric();
  check_direct_solver();
  check_errors();
}
