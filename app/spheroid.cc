// spheroid: parallel-plate compression of multicellular spheroids.
//
//   spheroid FILE.prm              run the scene
//   mpirun -np N spheroid FILE.prm the same on N ranks
//   spheroid --help                usage
//   spheroid --print-parameters    every entry with default and documentation

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <spheroid/core/simulator.h>

#include <fstream>
#include <iomanip>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>

namespace
{
  const char usage[] =
    "Usage: spheroid FILE.prm\n"
    "       mpirun -np N spheroid FILE.prm\n"
    "       spheroid --print-parameters\n"
    "       spheroid --help\n"
    "\n"
    "Simulates the parallel-plate compression of a multicellular spheroid\n"
    "(compress, hold, release) with a finite-strain viscoelastic solid\n"
    "(Model = solid). Results go to <Output directory>/statistics.csv\n"
    "(time, height, force, volume, ...) and solution.pvd for ParaView.\n";

  /// One line from a deal.II exception: only its own message, whitespace
  /// folded, without the file/line boilerplate.
  std::string
  one_line(const std::exception &error)
  {
    std::string text;
    if (const auto *deal_error =
          dynamic_cast<const dealii::ExceptionBase *>(&error))
      {
        std::ostringstream info;
        deal_error->print_info(info);
        text = info.str();
      }
    else
      text = error.what();
    text = std::regex_replace(text, std::regex("\\s+"), " ");
    text = std::regex_replace(text, std::regex("^ +| +$"), "");
    return text;
  }

  template <int dim>
  void
  run(dealii::ParameterHandler &prm, const bool print)
  {
    Spheroid::Simulator<dim>   simulator(prm, MPI_COMM_WORLD);
    const Spheroid::RunSummary summary = simulator.run();
    if (print)
      {
        const std::string &force_unit = summary.force_unit;
        std::ostringstream end_of_hold_force;
        end_of_hold_force << std::setprecision(4);
        if (summary.hold_completed)
          end_of_hold_force << 1e6 * summary.force_at_end_of_hold << force_unit;
        else
          end_of_hold_force << "(the run ends before the hold does)";
        std::cout << std::setprecision(4) << "\nSummary: " << summary.n_steps
                  << " steps to t = " << summary.final_time << " s\n"
                  << "  peak force             " << 1e6 * summary.peak_force
                  << force_unit << "\n"
                  << "  force at end of hold   " << end_of_hold_force.str()
                  << "\n"
                  << "  height at the end      " << 1e6 * summary.final_height
                  << " um\n";
        std::cout << "Results: " << prm.get("Output directory")
                  << "/statistics.csv and " << prm.get("Output directory")
                  << "/solution.pvd" << std::endl;
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool                               is_root =
    (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0);
  dealii::deal_II_exceptions::disable_abort_on_exception();

  dealii::ParameterHandler prm;
  Spheroid::declare_all_parameters(prm);

  if (argc != 2)
    {
      if (is_root)
        std::cerr << usage;
      return 2;
    }
  const std::string argument = argv[1];
  if (argument == "--help" || argument == "-h")
    {
      if (is_root)
        std::cout << usage;
      return 0;
    }
  if (argument == "--print-parameters")
    {
      if (is_root)
        prm.print_parameters(std::cout, dealii::ParameterHandler::PRM);
      return 0;
    }

  try
    {
      AssertThrow(std::ifstream(argument).good(),
                  dealii::ExcMessage("cannot open the parameter file '" +
                                     argument + "'"));
      prm.parse_input(argument);
      if (prm.get_integer("Dimension") == 2)
        run<2>(prm, is_root);
      else
        run<3>(prm, is_root);
    }
  catch (const std::exception &error)
    {
      if (is_root)
        std::cerr << "spheroid: error: " << one_line(error) << std::endl;
      return 1;
    }
  return 0;
}
