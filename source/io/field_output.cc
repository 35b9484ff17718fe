#include <deal.II/base/data_out_base.h>

#include <spheroid/io/field_output.h>

#include <fstream>

namespace Spheroid
{
  namespace IO
  {
    void
    FieldOutput::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Output");
      prm.declare_entry("Write fields",
                        "true",
                        dealii::Patterns::Bool(),
                        "Whether to write fields for ParaView (pvtu/pvd).");
      prm.declare_entry("Field output interval",
                        "6",
                        dealii::Patterns::Double(0),
                        "Simulated time between two field outputs [s]; 0 "
                        "writes every step. Fields are also written at t = 0, "
                        "at the phase boundaries and at the end.");
      prm.declare_entry("Subdivisions",
                        "2",
                        dealii::Patterns::Integer(1, 8),
                        "Patches per cell and direction, to show the curved "
                        "quadratic cells.");
      prm.leave_subsection();
    }



    void
    FieldOutput::parse_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Output");
      enabled        = prm.get_bool("Write fields");
      interval       = prm.get_double("Field output interval");
      n_subdivisions = prm.get_integer("Subdivisions");
      prm.leave_subsection();
    }



    bool
    FieldOutput::due(const double t, const bool forced) const
    {
      if (!enabled)
        return false;
      return forced || t >= last_output_time + interval * (1 - 1e-10);
    }



    template <int dim>
    void
    FieldOutput::write(const dealii::DataOut<dim> &data_out,
                       const double                t,
                       const std::string          &directory,
                       const MPI_Comm              mpi_communicator)
    {
      const std::string pvtu = data_out.write_vtu_with_pvtu_record(
        directory + "/", "solution", records.size(), mpi_communicator, 4);
      records.emplace_back(t, pvtu);
      last_output_time = t;
      if (dealii::Utilities::MPI::this_mpi_process(mpi_communicator) == 0)
        {
          std::ofstream pvd(directory + "/solution.pvd");
          dealii::DataOutBase::write_pvd_record(pvd, records);
        }
    }



    template void
    FieldOutput::write(const dealii::DataOut<2> &,
                       double,
                       const std::string &,
                       MPI_Comm);
    template void
    FieldOutput::write(const dealii::DataOut<3> &,
                       double,
                       const std::string &,
                       MPI_Comm);
  } // namespace IO
} // namespace Spheroid
