#include <deal.II/base/data_out_base.h>

#include <spheroid/io/field_output.h>

#include <boost/serialization/string.hpp>
#include <boost/serialization/utility.hpp>
#include <boost/serialization/vector.hpp>

#include <fstream>
#include <tuple>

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
      prm.declare_entry("Output format",
                        "vtu",
                        dealii::Patterns::Selection("vtu|hdf5"),
                        "vtu: solution_NNNN.pvtu with one .vtu piece a rank "
                        "and solution.pvd; hdf5: one solution_NNNN.h5 for "
                        "all ranks and solution.xdmf (both open in "
                        "ParaView).");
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
      hdf5           = (prm.get("Output format") == "hdf5");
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
      last_output_time = t;
      if (hdf5)
        {
          // Each cell keeps its own copy of its vertices: merged vertices
          // would carry one value of the fields that jump between cells
          // (the cell-wise von Mises stress, a discontinuous pressure).
          dealii::DataOutBase::DataOutFilter filter(
            dealii::DataOutBase::DataOutFilterFlags(
              /*filter_duplicate_vertices=*/false, /*xdmf_hdf5_output=*/true));
          data_out.write_filtered_data(filter);
          const std::string h5 =
            "solution_" +
            dealii::Utilities::int_to_string(xdmf_entries.size(), 4) + ".h5";
          data_out.write_hdf5_parallel(filter,
                                       directory + "/" + h5,
                                       mpi_communicator);
          xdmf_entries.push_back(
            data_out.create_xdmf_entry(filter, h5, t, mpi_communicator));
          data_out.write_xdmf_file(xdmf_entries,
                                   directory + "/solution.xdmf",
                                   mpi_communicator);
          return;
        }
      const std::string pvtu = data_out.write_vtu_with_pvtu_record(
        directory + "/", "solution", records.size(), mpi_communicator, 4);
      records.emplace_back(t, pvtu);
      if (dealii::Utilities::MPI::this_mpi_process(mpi_communicator) == 0)
        {
          std::ofstream pvd(directory + "/solution.pvd");
          dealii::DataOutBase::write_pvd_record(pvd, records);
        }
    }



    std::string
    FieldOutput::saved_state() const
    {
      const std::vector<char> bytes = dealii::Utilities::pack(
        std::make_tuple(records, xdmf_entries, last_output_time), false);
      return std::string(bytes.begin(), bytes.end());
    }



    void
    FieldOutput::restore_state(const std::string &state)
    {
      std::tie(records, xdmf_entries, last_output_time) =
        dealii::Utilities::unpack<
          std::tuple<std::vector<std::pair<double, std::string>>,
                     std::vector<dealii::XDMFEntry>,
                     double>>(std::vector<char>(state.begin(), state.end()),
                              false);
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
