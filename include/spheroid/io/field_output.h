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
     * Writes the fields of a model for ParaView: one solution-NNNN.pvtu (with
     * its .vtu pieces) per output time, and solution.pvd indexing them by
     * time (subsection "Output").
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

      /// The outputs written so far (time, pvtu file) and the time of the
      /// last, for checkpoints.
      const std::vector<std::pair<double, std::string>> &
      written() const
      {
        return records;
      }
      double
      last_time() const
      {
        return last_output_time;
      }
      /// Continues after the outputs @p written, the last at @p last_time.
      void
      restore(const std::vector<std::pair<double, std::string>> &written,
              const double                                       last_time)
      {
        records          = written;
        last_output_time = last_time;
      }

      double       interval       = 6;
      bool         enabled        = true;
      unsigned int n_subdivisions = 2;

    private:
      std::vector<std::pair<double, std::string>> records;
      double                                      last_output_time = -1e300;
    };
  } // namespace IO
} // namespace Spheroid

#endif
