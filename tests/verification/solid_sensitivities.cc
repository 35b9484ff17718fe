// Checks the solid's direct-differentiation sensitivities (what a fit uses
// as its Jacobian) against central differences of whole runs: an
// axisymmetric sphere through compression, hold and slow release between
// frictionless and between sticking plates, the derivatives of force and
// height with respect to Young's modulus, Alpha and Relaxation time at
// every row within 1e-5 of the largest derivative (for a height that the
// plates hold, of 1e-4 H0 per relative change).
// Newton is driven to its round-off floor in these runs, so that the
// differences of whole runs are accurate enough to judge (the step 1e-4
// leaves a truncation error of about 1e-8).

#include "verification_tools.h"

#include <fstream>
#include <iomanip>

using namespace dealii;

const std::string sphere_scene = R"(
  set Dimension = 2
  subsection Geometry
    set Shape = sphere
    set Symmetry = axisymmetric
    set Global refinement = 1
  end
  subsection Loading
    set Compression time = 8
    set Hold time = 6
    set End time = 20
  end
  subsection Time stepping
    set Time step = 1
  end
  subsection Solid solver
    set Relative tolerance = 1e-13
    set Absolute tolerance = 1e-15
  end
  subsection Output
    set Write fields = false
  end
)";

/// The run of the scene with plates of @p friction and @p entry scaled by
/// (1 + @p relative_change): its force and height columns, and with
/// @p sensitivities their derivatives.
struct Run
{
  std::vector<double>              force, height;
  std::vector<std::vector<double>> sensitivities;
};

Run
run(const std::string              &friction,
    const std::string              &entry,
    const double                    relative_change,
    const std::vector<std::string> &sensitivities = {})
{
  ParameterHandler prm;
  Testing::parse(prm,
                 sphere_scene + "set Output directory = run\n" +
                   "subsection Contact\n  set Friction = " + friction +
                   "\nend\n");
  prm.enter_subsection("Material");
  prm.set(entry, prm.get_double(entry) * (1 + relative_change));
  prm.leave_subsection();
  Spheroid::RunOptions options;
  options.verbose       = false;
  options.sensitivities = sensitivities;
  Spheroid::Simulator<2> simulator(prm, MPI_COMM_WORLD, options);
  simulator.run();
  const auto &names  = simulator.statistics_table().column_names();
  const auto  column = [&](const std::string &name) {
    const std::size_t k =
      std::find(names.begin(), names.end(), name) - names.begin();
    std::vector<double> values;
    for (const auto &row : simulator.statistics_table().finished_rows())
      values.push_back(row[k]);
    return values;
  };
  return {column("force"), column("height"), simulator.sensitivity_rows()};
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                    logfile("output");
  deallog.attach(logfile);
  deallog.depth_console(0);

  const std::vector<std::string> entries = {"Young's modulus",
                                            "Alpha",
                                            "Relaxation time"};
  for (const std::string friction : {"frictionless", "sticking"})
    {
      deallog.push(friction);
      const Run exact = run(friction, entries[0], 0, entries);
      deallog << "rows: " << exact.sensitivities.size() << std::endl;
      for (unsigned int k = 0; k < entries.size(); ++k)
        {
          ParameterHandler prm;
          Testing::parse(prm, sphere_scene);
          prm.enter_subsection("Material");
          const double value = prm.get_double(entries[k]);
          prm.leave_subsection();
          const double h     = 1e-4;
          const Run    plus  = run(friction, entries[k], h);
          const Run    minus = run(friction, entries[k], -h);
          for (const bool force : {true, false})
            {
              std::vector<double> difference, derivative;
              for (unsigned int i = 0; i < exact.sensitivities.size(); ++i)
                {
                  difference.push_back(
                    force ?
                      (plus.force[i] - minus.force[i]) / (2 * h * value) :
                      (plus.height[i] - minus.height[i]) / (2 * h * value));
                  derivative.push_back(
                    exact.sensitivities[i][k + (force ? 0 : entries.size())]);
                }
              if (std::getenv("SPHEROID_ALL_ROWS"))
                for (unsigned int i = 0; i < difference.size(); ++i)
                  std::cout << std::setprecision(12) << "    row " << i << ": "
                            << derivative[i] << " " << difference[i]
                            << std::endl;
              // A height that the plates hold has no derivative (the runs'
              // heights differ by round-off, 1e-20 m, and the sensitivities
              // resolve it to about 1e-10 H0 per relative change: their
              // right-hand sides are differences of residuals at the
              // relative step 1e-7); its scale is then 1e-4 H0 per unit
              // relative change of the entry.
              double largest = (force ? 0 : 1e-4 * 220e-6 / value);
              for (const double d : difference)
                largest = std::max(largest, std::abs(d));
              Testing::check_below(
                "d(" + std::string(force ? "force" : "height") + ")/d(" +
                  entries[k] + "): max error / max derivative",
                Testing::max_difference(derivative, difference, largest),
                1e-5);
            }
        }
      deallog.pop();
    }
}
