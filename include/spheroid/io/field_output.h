#ifndef spheroid_io_field_output_h
#define spheroid_io_field_output_h

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/numerics/data_out.h>

#include <string>
#include <utility>
#include <vector>

namespace Spheroid
{
  namespace IO
  {
    /**
     * Writes the fields of a model for ParaView (subsection "Output"): one
     * solution_NNNN.pvtu (with a .vtu piece a rank) per output time and
     * solution.pvd indexing them by time, or, with Output format = hdf5,
     * one solution_NNNN.h5 (written by all ranks together) and
     * solution.xdmf.
     */
    class FieldOutput
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);

      /// Whether fields are due at time @p t; @p forced at phase boundaries
      /// and at the end.
      bool
      due(const double t, const bool forced) const;

      /// Writes the patches of @p data_out for time @p t.
      template <int dim>
      void
      write(const dealii::DataOut<dim> &data_out,
            const double                t,
            const std::string          &directory,
            const MPI_Comm              mpi_communicator);

      /// The outputs written so far, as bytes (for checkpoints).
      std::string
      saved_state() const;
      /// Continues after the outputs of saved_state().
      void
      restore_state(const std::string &state);

      double       interval       = 6;
      bool         enabled        = true;
      unsigned int n_subdivisions = 2;
      /// HDF5 and XDMF instead of VTU and PVD.
      bool hdf5 = false;

    private:
      std::vector<std::pair<double, std::string>> records;
      std::vector<dealii::XDMFEntry>              xdmf_entries;
      double                                      last_output_time = -1e300;
    };
  } // namespace IO
} // namespace Spheroid

#endif
