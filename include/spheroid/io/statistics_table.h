#ifndef spheroid_io_statistics_table_h
#define spheroid_io_statistics_table_h

#include <deal.II/base/mpi.h>

#include <string>
#include <utility>
#include <vector>

namespace Spheroid
{
  namespace IO
  {
    /**
     * The rows of statistics.csv: one row per accepted step, columns in the
     * order in which the first row introduced them.  Rank 0 rewrites the whole
     * file after every row through a temporary file and a rename, so the file
     * on disk is always complete and valid, even if the run is killed.
     * Beside it, statistics.md documents each column and its unit.
     *
     * (deal.II's TableHandler writes no CSV, and the contract fixes CSV.)
     */
    class StatisticsTable
    {
    public:
      StatisticsTable(const std::string &filename,
                      const MPI_Comm     mpi_communicator);

      /// Sets @p column of the row being built.
      void
      add_value(const std::string &column, const double value);

      /// Checks that every value of the row is finite, appends it and writes
      /// the file.  A row with a NaN or an infinity is refused with an
      /// exception naming the column, and nothing is written.
      void
      finish_row();

      /// Value of @p column in the last finished row.
      double
      last_value(const std::string &column) const;

      /// The column names, in the file's order.
      const std::vector<std::string> &
      column_names() const
      {
        return columns;
      }

      /// The finished rows, exactly (the file holds 12 digits).
      const std::vector<std::vector<double>> &
      finished_rows() const
      {
        return rows;
      }

      /// Replaces the table by @p names and @p values (from a checkpoint)
      /// and writes the file.
      void
      restore(const std::vector<std::string>         &names,
              const std::vector<std::vector<double>> &values);

    private:
      void
      write() const;
      /// @p row as a line of the file, in the current columns.
      std::string
      formatted_row(const std::vector<double> &row) const;
      /// Formats all rows again (the columns or the rows were replaced).
      void
      format_rows();
      /// Writes the documentation of the columns beside the file, with the
      /// extension .md (statistics.md).
      void
      write_documentation() const;

      std::string                                 filename;
      MPI_Comm                                    mpi_communicator;
      std::vector<std::string>                    columns;
      std::vector<std::pair<std::string, double>> current_row;
      std::vector<std::vector<double>>            rows;
      /// The rows as written, each formatted once: rewriting the whole file
      /// after every step must not format every earlier row again.
      std::string formatted_rows;
    };

    /// The columns of a statistics.csv file read back, for tests and reports.
    struct StatisticsData
    {
      std::vector<std::string>         names;
      std::vector<std::vector<double>> columns;

      /// The column called @p name; throws if there is none.
      const std::vector<double> &
      column(const std::string &name) const;
    };

    /// Reads a file written by StatisticsTable; throws with the file name and
    /// line on a malformed file.
    StatisticsData
    read_statistics(const std::string &filename);
  } // namespace IO
} // namespace Spheroid

#endif
