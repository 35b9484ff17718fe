// spheroid: parallel-plate compression of multicellular spheroids.
//
//   spheroid FILE.prm              run the scene
//   mpirun -np N spheroid FILE.prm the same on N ranks
//   spheroid --validate FILE.prm   check the scene without running it
//   spheroid --print-parameters    every entry with default and documentation
//   spheroid --version             version, git commit, deal.II version
//   spheroid --help                usage and the statistics columns

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <spheroid/core/simulator.h>
#include <spheroid/core/version.h>
#include <spheroid/fit/curve_fit.h>
#include <spheroid/io/screen_log.h>
#include <spheroid/io/statistics_columns.h>

#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace
{
  const char usage[] =
    "Usage: spheroid FILE.prm                  run the scene\n"
    "       mpirun -np N spheroid FILE.prm     the same on N MPI ranks\n"
    "       spheroid --validate FILE.prm       check the scene, do not run it\n"
    "       spheroid --print-parameters        every entry, its default and\n"
    "                                          documentation\n"
    "       spheroid --version                 version, commit, deal.II\n"
    "       spheroid --help                    this text\n"
    "\n"
    "Simulates the parallel-plate compression of a multicellular spheroid\n"
    "(compress at constant speed, hold, release) with one of two models:\n"
    "  Model = solid  a finite-strain viscoelastic solid (neo-Hookean spring\n"
    "                 and Maxwell branches) on a mesh of the sample\n"
    "  Model = fluid  an Eulerian viscoelastic fluid with a free surface (a\n"
    "                 level set on a fixed box around the sample)\n"
    "in 2D, axisymmetric or 3D.  A .prm file holds only the entries it\n"
    "changes; everything has a default.\n"
    "\n"
    "In <Output directory>: statistics.csv (one row per time step: time,\n"
    "height, force, volume, ...), statistics.md (what each column means and\n"
    "its unit), solution.pvd for ParaView, parameters.prm and\n"
    "parameters.json (every parameter of the run), log.txt (the screen\n"
    "output) and, with Checkpointing/Steps between checkpoints > 0, a\n"
    "checkpoint that Resume computation = auto | true continues from.\n"
    "\n"
    "With subsection Fit (Measured data = a CSV of time, force[, height] or\n"
    "a Microsquisher export) the run is a fit of Material entries to the\n"
    "measured curve: fit.csv (parameter, value, standard error, 95 %\n"
    "interval), fit.txt, fit-curve.csv, fit_history.csv and a forward run\n"
    "with the fitted values (doc/fitting.md).\n"
    "\n"
    "The columns of statistics.csv:\n";

  /// The usage text with the documentation of every statistics column.
  std::string
  help_text()
  {
    std::ostringstream text;
    text << usage;
    for (const Spheroid::IO::ColumnDescription &column :
         Spheroid::IO::statistics_columns())
      text << "  " << std::left << std::setw(28) << column.name << "["
           << column.unit << "] " << column.meaning << "\n";
    return text.str();
  }

  /// Thrown after an error has been printed (and logged).
  struct ReportedError
  {};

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

  void
  report_error(const std::exception &error, const bool is_root)
  {
    if (is_root)
      std::cerr << "spheroid: error: " << one_line(error) << std::endl;
  }

  void
  print_summary(const Spheroid::RunSummary &summary,
                const std::string          &directory)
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
              << "  force at end of hold   " << end_of_hold_force.str() << "\n"
              << "  height at the end      " << 1e6 * summary.final_height
              << " um\n";
    std::cout << "Results: " << directory << "/statistics.csv and " << directory
              << "/solution.pvd" << std::endl;
  }

  void
  print_start(const std::string &prm_file)
  {
    const std::time_t now = std::time(nullptr);
    std::cout << Spheroid::version_line() << "\n"
              << prm_file << " on "
              << dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD)
              << " MPI rank(s), started "
              << std::put_time(std::localtime(&now), "%F %T %Z") << std::endl;
  }

  /// Fits the Material entries of subsection Fit to its Measured data, or
  /// with @p validate_only checks the fit's entries, its data and its scene.
  template <int dim>
  void
  fit(dealii::ParameterHandler &prm,
      const std::string        &prm_file,
      const bool                validate_only,
      const bool                is_root)
  {
    Spheroid::Fit::validate_fit(prm);
    // A fit starts afresh; its forward runs take no checkpoints.
    prm.set("Resume computation", "false");
    {
      Spheroid::Simulator<dim> scene(prm, MPI_COMM_WORLD);
    }
    if (validate_only)
      {
        if (is_root)
          std::cout << prm_file
                    << ": valid (a fit, Model = " << prm.get("Model")
                    << ", Dimension = " << dim << ")" << std::endl;
        return;
      }
    const std::string       directory = prm.get("Output directory");
    Spheroid::IO::ScreenLog log(directory + "/log.txt", MPI_COMM_WORLD, false);
    if (is_root)
      print_start(prm_file);
    try
      {
        Spheroid::Fit::run_fit<dim>(prm, MPI_COMM_WORLD);
        if (is_root)
          std::cout << "Results: " << directory << "/fit.csv, " << directory
                    << "/fit.txt, " << directory << "/fit-curve.csv, "
                    << directory << "/fit_history.csv and the fitted run's "
                    << directory << "/statistics.csv" << std::endl;
      }
    catch (const std::exception &error)
      {
        report_error(error, is_root);
        throw ReportedError();
      }
  }

  /// Runs the scene of @p prm (read from @p prm_file), or with
  /// @p validate_only only checks it: the simulator's construction parses
  /// and checks every entry.
  template <int dim>
  void
  run(dealii::ParameterHandler &prm,
      const std::string        &prm_file,
      const bool                validate_only,
      const bool                is_root)
  {
    if (Spheroid::Fit::is_fit(prm))
      return fit<dim>(prm, prm_file, validate_only, is_root);
    Spheroid::Simulator<dim> simulator(prm, MPI_COMM_WORLD);
    if (validate_only)
      {
        if (is_root)
          std::cout << prm_file << ": valid (Model = " << prm.get("Model")
                    << ", Dimension = " << dim << ")" << std::endl;
        return;
      }
    const std::string       directory = prm.get("Output directory");
    Spheroid::IO::ScreenLog log(directory + "/log.txt",
                                MPI_COMM_WORLD,
                                simulator.resumes());
    if (is_root)
      print_start(prm_file);
    try
      {
        const Spheroid::RunSummary summary = simulator.run();
        if (is_root)
          print_summary(summary, directory);
      }
    catch (const std::exception &error)
      {
        report_error(error, is_root);
        throw ReportedError();
      }
  }

  /// Keeps Open MPI's parallel file I/O (mesh checkpoints, HDF5 fields)
  /// away from its shared-memory file-pointer component: that component
  /// guards each file by a named semaphore in /dev/shm, named after the
  /// file's base name, which a run killed during a write leaves locked, so
  /// every later run on the machine that opens a file of that name (the
  /// next checkpoint, the resumed run) waits for it forever.  The program
  /// never uses shared file pointers; a user's own choice of the component
  /// (OMPI_MCA_sharedfp) is kept.  Other MPI libraries ignore the variable.
  void
  avoid_shared_memory_file_pointers()
  {
    setenv("OMPI_MCA_sharedfp", "^sm", /* overwrite = */ 0);
  }

  /// A process started without mpirun is an MPI singleton, for which Open
  /// MPI by default starts a helper daemon that would let it spawn or
  /// connect to further processes.  The program never does either, and the
  /// daemon's start is a sixth of a small scene's run (a fit repeats that
  /// run).  Processes started by mpirun, and a user's own choice, are left
  /// as they are; other MPI libraries ignore the variable.
  void
  start_singleton_without_daemon()
  {
    if (std::getenv("OMPI_COMM_WORLD_SIZE") == nullptr &&
        std::getenv("PMIX_RANK") == nullptr)
      setenv("OMPI_MCA_ess_singleton_isolated", "1", /* overwrite = */ 0);
  }
} // namespace

int
main(int argc, char **argv)
{
  avoid_shared_memory_file_pointers();
  start_singleton_without_daemon();
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool                               is_root =
    (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0);
  dealii::deal_II_exceptions::disable_abort_on_exception();

  dealii::ParameterHandler prm;
  Spheroid::declare_all_parameters(prm);

  const std::vector<std::string> arguments(argv + 1, argv + argc);
  const bool validate = (arguments.size() == 2 && arguments[0] == "--validate");
  if (arguments.size() != 1 && !validate)
    {
      if (is_root)
        std::cerr << usage;
      return 2;
    }
  const std::string &argument = arguments[0];
  if (argument == "--help" || argument == "-h")
    {
      if (is_root)
        std::cout << help_text();
      return 0;
    }
  if (argument == "--version")
    {
      if (is_root)
        std::cout << Spheroid::version_line() << std::endl;
      return 0;
    }
  if (argument == "--print-parameters")
    {
      if (is_root)
        prm.print_parameters(std::cout, dealii::ParameterHandler::PRM);
      return 0;
    }

  const std::string prm_file = validate ? arguments[1] : argument;
  try
    {
      AssertThrow(std::ifstream(prm_file).good(),
                  dealii::ExcMessage("cannot open the parameter file '" +
                                     prm_file + "'"));
      prm.parse_input(prm_file);
      if (prm.get_integer("Dimension") == 2)
        run<2>(prm, prm_file, validate, is_root);
      else
        run<3>(prm, prm_file, validate, is_root);
    }
  catch (const ReportedError &)
    {
      return 1;
    }
  catch (const std::exception &error)
    {
      report_error(error, is_root);
      return 1;
    }
  return 0;
}
