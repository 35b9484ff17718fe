#include <deal.II/base/exceptions.h>

#include <spheroid/core/mumps_solver.h>
#include <spheroid/core/solve_failure.h>

#include <Epetra_CrsMatrix.h>
#include <dmumps_c.h>

namespace Spheroid
{
  using namespace dealii;

  namespace
  {
    /// MUMPS' control entries are numbered from 1.
    int &
    icntl(DMUMPS_STRUC_C &mumps, const int i)
    {
      return mumps.icntl[i - 1];
    }

    /// MUMPS' error codes for too little working memory, which a larger
    /// relaxation (ICNTL(14)) cures.
    bool
    lacks_memory(const int error)
    {
      return error == -8 || error == -9 || error == -14 || error == -15 ||
             error == -17 || error == -20;
    }
  } // namespace



  struct MumpsSolver::Instance
  {
    DMUMPS_STRUC_C mumps;
  };



  MumpsSolver::MumpsSolver(const MPI_Comm comm, const bool symmetric)
    : symmetric(symmetric)
    , instance(std::make_unique<Instance>())
  {
    // A communicator of its own keeps MUMPS' messages apart from the
    // program's.
    MPI_Comm_dup(comm, &this->comm);
    DMUMPS_STRUC_C &mumps = instance->mumps;
    mumps.job             = -1;
    mumps.par             = 1;
    mumps.sym             = symmetric ? 2 : 0;
    mumps.comm_fortran    = static_cast<MUMPS_INT>(MPI_Comm_c2f(this->comm));
    dmumps_c(&mumps);
    // Silent: errors are reported through INFOG(1).
    icntl(mumps, 1) = -1;
    icntl(mumps, 2) = -1;
    icntl(mumps, 3) = -1;
    icntl(mumps, 4) = 0;
  }



  MumpsSolver::~MumpsSolver()
  {
    instance->mumps.job = -2;
    dmumps_c(&instance->mumps);
    MPI_Comm_free(&comm);
  }



  void
  MumpsSolver::run(const int job, const std::string &what)
  {
    DMUMPS_STRUC_C &mumps = instance->mumps;
    mumps.job             = job;
    dmumps_c(&mumps);
    // Too little working memory (delayed pivots need more than MUMPS
    // estimated): the phase is repeated with the relaxation doubled, up to
    // four times.
    for (unsigned int retry = 0; retry < 4 && lacks_memory(mumps.infog[0]);
         ++retry)
      {
        icntl(mumps, 14) = 2 * std::max(icntl(mumps, 14), 20);
        dmumps_c(&mumps);
      }
    if (mumps.infog[0] < 0)
      throw SolveFailure(
        "MUMPS: " + what +
        " failed (INFOG(1) = " + std::to_string(mumps.infog[0]) +
        ", INFOG(2) = " + std::to_string(mumps.infog[1]) + ")" +
        (mumps.infog[0] == -10 ? ": singular matrix" : "") + ".");
  }



  void
  MumpsSolver::copy_values(const TrilinosWrappers::SparseMatrix &matrix)
  {
    // In place: MUMPS keeps a pointer to the values.  Every rank learns
    // whether any rank's pattern changed (by its number of entries), so
    // that all stop before MUMPS' collective phases.
    const Epetra_CrsMatrix &epetra = matrix.trilinos_matrix();
    const bool              same_pattern =
      static_cast<std::size_t>(epetra.NumMyNonzeros()) == read_entry.size();
    AssertThrow(Utilities::MPI::min(same_pattern ? 1 : 0, comm) == 1,
                ExcMessage("MUMPS: the matrix's pattern changed since its "
                           "analysis."));
    std::size_t entry = 0, i = 0;
    for (int r = 0; r < epetra.NumMyRows(); ++r)
      {
        int     n_entries;
        double *row_values;
        int    *row_columns;
        epetra.ExtractMyRowView(r, n_entries, row_values, row_columns);
        for (int k = 0; k < n_entries; ++k, ++entry)
          if (read_entry[entry])
            values[i++] = row_values[k];
      }
  }



  void
  MumpsSolver::analyse(const TrilinosWrappers::SparseMatrix &matrix,
                       const std::vector<int>               &order)
  {
    const Epetra_CrsMatrix &epetra = matrix.trilinos_matrix();
    rows.clear();
    columns.clear();
    read_entry.clear();
    for (int r = 0; r < epetra.NumMyRows(); ++r)
      {
        int     n_entries;
        double *row_values;
        int    *row_columns;
        epetra.ExtractMyRowView(r, n_entries, row_values, row_columns);
        const int row = epetra.GRID(r);
        for (int k = 0; k < n_entries; ++k)
          {
            const int column = epetra.GCID(row_columns[k]);
            read_entry.push_back(!symmetric || column <= row);
            if (read_entry.back())
              {
                rows.push_back(row + 1);
                columns.push_back(column + 1);
              }
          }
      }
    values.resize(rows.size());
    copy_values(matrix);

    DMUMPS_STRUC_C &mumps   = instance->mumps;
    const int       n_ranks = Utilities::MPI::n_mpi_processes(comm);
    const int       rank    = Utilities::MPI::this_mpi_process(comm);
    mumps.n                 = matrix.m();
    if (n_ranks == 1)
      {
        icntl(mumps, 18) = 0;
        mumps.nnz        = rows.size();
        mumps.irn        = rows.data();
        mumps.jcn        = columns.data();
        mumps.a          = values.data();
      }
    else
      {
        icntl(mumps, 18) = 3;
        mumps.nnz_loc    = rows.size();
        mumps.irn_loc    = rows.data();
        mumps.jcn_loc    = columns.data();
        mumps.a_loc      = values.data();
      }
    pivot_order = order;
    if (rank == 0 && !pivot_order.empty())
      {
        icntl(mumps, 7) = 1;
        mumps.perm_in   = pivot_order.data();
      }

    // The owned rows of every rank, for gathering the right-hand side.
    std::vector<int> owned;
    for (int r = 0; r < epetra.NumMyRows(); ++r)
      owned.push_back(epetra.GRID(r));
    const int n_owned = owned.size();
    owned_counts.assign(n_ranks, 0);
    MPI_Gather(&n_owned, 1, MPI_INT, owned_counts.data(), 1, MPI_INT, 0, comm);
    owned_offsets.assign(n_ranks + 1, 0);
    for (int p = 0; p < n_ranks; ++p)
      owned_offsets[p + 1] = owned_offsets[p] + owned_counts[p];
    owned_indices.resize(rank == 0 ? owned_offsets.back() : 0);
    MPI_Gatherv(owned.data(),
                n_owned,
                MPI_INT,
                owned_indices.data(),
                owned_counts.data(),
                owned_offsets.data(),
                MPI_INT,
                0,
                comm);
    dense_rhs.assign(rank == 0 ? mumps.n : 0, 0.);

    run(1, "the analysis");
    analysed = true;
  }



  void
  MumpsSolver::factorise(const TrilinosWrappers::SparseMatrix &matrix)
  {
    Assert(analysed, ExcMessage("MumpsSolver: factorise before analyse"));
    copy_values(matrix);
    run(2, "the numeric factorisation");
  }



  void
  MumpsSolver::solve(TrilinosWrappers::MPI::Vector       &x,
                     const TrilinosWrappers::MPI::Vector &rhs)
  {
    Assert(rhs.trilinos_vector().Map().SameAs(x.trilinos_vector().Map()),
           ExcMessage("MumpsSolver: x and rhs are partitioned differently"));
    DMUMPS_STRUC_C     &mumps     = instance->mumps;
    const int           rank      = Utilities::MPI::this_mpi_process(comm);
    const double       *local_rhs = rhs.trilinos_vector()[0];
    const int           n_owned   = rhs.locally_owned_size();
    std::vector<double> gathered(rank == 0 ? owned_indices.size() : 0);
    MPI_Gatherv(local_rhs,
                n_owned,
                MPI_DOUBLE,
                gathered.data(),
                owned_counts.data(),
                owned_offsets.data(),
                MPI_DOUBLE,
                0,
                comm);
    if (rank == 0)
      {
        for (unsigned int i = 0; i < owned_indices.size(); ++i)
          dense_rhs[owned_indices[i]] = gathered[i];
        mumps.rhs  = dense_rhs.data();
        mumps.nrhs = 1;
        mumps.lrhs = mumps.n;
      }
    run(3, "the solve");
    if (rank == 0)
      for (unsigned int i = 0; i < owned_indices.size(); ++i)
        gathered[i] = dense_rhs[owned_indices[i]];
    MPI_Scatterv(gathered.data(),
                 owned_counts.data(),
                 owned_offsets.data(),
                 MPI_DOUBLE,
                 x.trilinos_vector()[0],
                 n_owned,
                 MPI_DOUBLE,
                 0,
                 comm);
  }
} // namespace Spheroid
