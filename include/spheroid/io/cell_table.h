#ifndef spheroid_io_cell_table_h
#define spheroid_io_cell_table_h

#include <deal.II/base/mpi.h>
#include <deal.II/base/point.h>

#include <string>
#include <vector>

namespace Spheroid
{
  namespace IO
  {
    /// One cell of a CellTable: where its centre is and the values there.
    template <int dim>
    struct CellSample
    {
      dealii::Point<dim>  centre;
      std::vector<double> values;
    };

    /**
     * Writes the samples of all ranks (rank 0 gathers and writes) as a CSV
     * file with the header `x,y[,z],<value names>`, one row per cell: a
     * field at a glance for scripts and plots without a VTK reader (the
     * reports draw the von Mises maps from it).  Written to a temporary
     * file and renamed, so a reader never sees half a table.
     */
    template <int dim>
    void
    write_cell_table(const std::string                  &filename,
                     const std::vector<std::string>     &value_names,
                     const std::vector<CellSample<dim>> &local_samples,
                     const MPI_Comm                      mpi_communicator);
  } // namespace IO
} // namespace Spheroid

#endif
