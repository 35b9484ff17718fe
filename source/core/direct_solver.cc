#include <deal.II/base/exceptions.h>

#include <spheroid/core/direct_solver.h>
#include <spheroid/core/solve_failure.h>

#include <deal.II/base/mpi.h>

#include <Amesos.h>
#include <Amesos_Mumps.h>
#include <metis.h>

#include <boost/serialization/utility.hpp>
#include <boost/serialization/vector.hpp>

namespace Spheroid
{
  using namespace dealii;

  DirectSolver::DirectSolver(const std::string &solver_name,
                             const std::string &entry,
                             const bool         metis_ordering,
                             const bool         symmetric)
    : solver_name(solver_name)
    , entry(entry)
    , metis_ordering(metis_ordering)
    , symmetric(symmetric)
  {}



  void
  DirectSolver::declare_ordering_parameter(ParameterHandler &prm)
  {
    prm.declare_entry("Direct solver ordering",
                      "automatic",
                      Patterns::Selection("automatic|metis"),
                      "The fill-reducing ordering of Amesos_Mumps: automatic "
                      "(MUMPS chooses among its own) or metis (METIS's "
                      "nested dissection of the matrix graph, gathered on "
                      "one rank).");
  }



  void
  DirectSolver::compute_metis_ordering(
    const TrilinosWrappers::SparseMatrix &matrix)
  {
    // This rank's rows of the graph (without the diagonal), in global
    // indices, gathered on rank 0, where MUMPS wants its ordering.
    const Epetra_CrsMatrix &epetra = matrix.trilinos_matrix();
    const MPI_Comm          comm   = matrix.get_mpi_communicator();
    std::vector<std::pair<int, std::vector<int>>> local_rows;
    for (int r = 0; r < epetra.NumMyRows(); ++r)
      {
        int     n_entries;
        double *values;
        int    *columns;
        epetra.ExtractMyRowView(r, n_entries, values, columns);
        const int        row = epetra.GRID(r);
        std::vector<int> neighbours;
        for (int k = 0; k < n_entries; ++k)
          if (epetra.GCID(columns[k]) != row)
            neighbours.push_back(epetra.GCID(columns[k]));
        local_rows.emplace_back(row, std::move(neighbours));
      }
    const auto all_rows = dealii::Utilities::MPI::gather(comm, local_rows, 0);
    pivot_order.clear();
    if (dealii::Utilities::MPI::this_mpi_process(comm) != 0)
      return;

    const idx_t                   n = matrix.m();
    std::vector<std::vector<int>> graph(n);
    for (const auto &rank_rows : all_rows)
      for (const auto &[row, neighbours] : rank_rows)
        graph[row] = neighbours;
    std::vector<idx_t> offsets(1, 0), adjacency;
    for (const std::vector<int> &neighbours : graph)
      {
        adjacency.insert(adjacency.end(), neighbours.begin(), neighbours.end());
        offsets.push_back(adjacency.size());
      }
    std::vector<idx_t> permutation(n), inverse(n);
    idx_t              options[METIS_NOPTIONS];
    METIS_SetDefaultOptions(options);
    options[METIS_OPTION_NUMBERING] = 0;
    idx_t n_vertices                = n;
    AssertThrow(METIS_NodeND(&n_vertices,
                             offsets.data(),
                             adjacency.data(),
                             nullptr,
                             options,
                             permutation.data(),
                             inverse.data()) == METIS_OK,
                ExcMessage(entry + ": METIS could not order the matrix."));
    // MUMPS: PERM_IN(i) is the (1-based) position of unknown i in the
    // pivot order, which is METIS's inverse permutation.
    pivot_order.resize(n);
    for (idx_t i = 0; i < n; ++i)
      pivot_order[i] = inverse[i] + 1;
  }



  void
  DirectSolver::reset()
  {
    solver.reset();
    problem.reset();
    mumps.reset();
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
    if (symmetric && solver_name == "Amesos_Mumps")
      {
        if (!mumps)
          {
            if (metis_ordering)
              compute_metis_ordering(matrix);
            mumps = std::make_unique<MumpsSolver>(matrix.get_mpi_communicator(),
                                                  /* symmetric = */ true);
            mumps->analyse(matrix, pivot_order);
            bound_matrix = &matrix;
            bound_x      = &x;
            bound_rhs    = &rhs;
          }
        if (refactorise || !factorised)
          {
            mumps->factorise(matrix);
            factorised = true;
          }
        mumps->solve(x, rhs);
        return;
      }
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
        if (metis_ordering)
          if (auto *mumps = dynamic_cast<Amesos_Mumps *>(solver.get()))
            {
              compute_metis_ordering(matrix);
              mumps->SetICNTL(7, 1);
              mumps->SetOrdering(pivot_order.data());
            }
        if (solver->SymbolicFactorization() != 0)
          throw SolveFailure(solver_name + ": symbolic factorisation failed.");
        bound_matrix = &matrix;
        bound_x      = &x;
        bound_rhs    = &rhs;
      }
    if (refactorise || !factorised)
      {
        if (solver->NumericFactorization() != 0)
          throw SolveFailure(solver_name + ": numeric factorisation failed "
                                           "(singular matrix?).");
        factorised = true;
      }
    if (solver->Solve() != 0)
      throw SolveFailure(solver_name + ": the solve failed.");
  }
} // namespace Spheroid
