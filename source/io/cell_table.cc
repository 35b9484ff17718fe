#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <spheroid/io/cell_table.h>

#include <cstdio>
#include <fstream>
#include <iomanip>

namespace Spheroid
{
  namespace IO
  {
    template <int dim>
    void
    write_cell_table(const std::string                  &filename,
                     const std::vector<std::string>     &value_names,
                     const std::vector<CellSample<dim>> &local_samples,
                     const MPI_Comm                      mpi_communicator)
    {
      // Flatten each rank's samples into one vector of doubles to gather.
      const unsigned int  row_length = dim + value_names.size();
      std::vector<double> local;
      local.reserve(local_samples.size() * row_length);
      for (const CellSample<dim> &sample : local_samples)
        {
          AssertDimension(sample.values.size(), value_names.size());
          for (unsigned int d = 0; d < dim; ++d)
            local.push_back(sample.centre[d]);
          local.insert(local.end(), sample.values.begin(), sample.values.end());
        }
      const std::vector<std::vector<double>> all =
        dealii::Utilities::MPI::gather(mpi_communicator, local, 0);
      if (dealii::Utilities::MPI::this_mpi_process(mpi_communicator) != 0)
        return;

      const std::string temporary = filename + ".tmp";
      {
        std::ofstream out(temporary);
        AssertThrow(out, dealii::ExcMessage("cannot write " + temporary));
        const char *coordinates[] = {"x", "y", "z"};
        for (unsigned int d = 0; d < dim; ++d)
          out << (d > 0 ? "," : "") << coordinates[d];
        for (const std::string &name : value_names)
          out << ',' << name;
        out << '\n' << std::setprecision(8);
        for (const std::vector<double> &rank_rows : all)
          for (unsigned int i = 0; i < rank_rows.size(); ++i)
            out << rank_rows[i] << ((i + 1) % row_length == 0 ? '\n' : ',');
      }
      AssertThrow(std::rename(temporary.c_str(), filename.c_str()) == 0,
                  dealii::ExcMessage("cannot rename " + temporary + " to " +
                                     filename));
    }



    template void
    write_cell_table<2>(const std::string &,
                        const std::vector<std::string> &,
                        const std::vector<CellSample<2>> &,
                        const MPI_Comm);
    template void
    write_cell_table<3>(const std::string &,
                        const std::vector<std::string> &,
                        const std::vector<CellSample<3>> &,
                        const MPI_Comm);
  } // namespace IO
} // namespace Spheroid
