// The two ways the fluid's sample meets the ambient medium at its surface
// (Fluid solver/Interface integration) on a homogeneous cylinder between
// frictionless plates, on the program's default cells (axisymmetric,
// R = 110 um, H = 220 um, E0 = 3 kPa, alpha = 0.5, beta = 0.05,
// lambda1 = 2 s; 5 um/s for 20 s, a 30 s hold, the slow release), against
// the exact solution of the fluid law over the whole protocol:
// - `smoothed' (the default): the largest force error 9.9 % of the peak,
//   at the end of the hold (asserted: 10.5 %);
// - `cut cells' (each side of a cut cell over its own part, the ambient
//   side with a pressure of its own): 7.0 to 7.1 % (asserted: 7.5 %), and
//   below the smoothed one's;
// both: heights within 0.7 % of H0 (asserted: 1 %), the retreating plate
// never pulls (force at or above -0.1 % of the peak; measured -0.02 %),
// volume kept.  The mid-plane section force is not checked with cut cells:
// the ambient side's pressure of the cut cells it crosses is poorly
// determined where that side is small (up to 6 % of the peak,
// doc/verification.md).

#include "verification_tools.h"

#include <fstream>

using namespace dealii;

namespace
{
  Testing::HomogeneousComparison
  run(const std::string &integration)
  {
    const double R = 110e-6;
    return Testing::run_homogeneous(R"(
      set Model = fluid
      set Dimension = 2
      set Output directory = cylinder-)" +
                                      integration.substr(0, 3) + R"(
      subsection Geometry
        set Shape = cylinder
        set Radius = 110e-6
        set Height = 220e-6
        set Symmetry = axisymmetric
      end
      subsection Loading
        set Plate speed = 5e-6
        set Compression time = 20
        set Hold time = 30
        set Release = slow
        set End time = 70
      end
      subsection Material
        set Young's modulus = 3e3
        set Alpha = 0.5
        set Beta = 0.05
        set Relaxation time = 2
      end
      subsection Fluid solver
        set Interface integration = )" +
                                      integration + R"(
      end
      subsection Output
        set Write fields = false
      end
    )",
                                    false,
                                    numbers::PI * R * R);
  }

  /// Checks one run; returns its largest force error over the peak.
  double
  check(const std::string &integration, const double force_bound)
  {
    deallog << "Interface integration = " << integration << std::endl;
    const Testing::HomogeneousComparison result = run(integration);
    const std::vector<double> &force = result.statistics.column("force");
    const double               peak =
      *std::max_element(result.exact_force.begin(), result.exact_force.end());
    const double error =
      Testing::max_difference(force, result.exact_force, peak);
    Testing::check_below("max force error / peak force", error, force_bound);
    Testing::check_below("max height error / initial height",
                         Testing::max_difference(result.statistics.column(
                                                   "height"),
                                                 result.exact_height,
                                                 result.initial_height),
                         1e-2);
    Testing::check_below("largest pull / peak force",
                         -*std::min_element(force.begin(), force.end()) / peak,
                         1e-3);
    Testing::check_volume_kept(result.statistics, 1e-3);
    return error;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                    logfile("output");
  deallog.attach(logfile);
  deallog.depth_console(0);

  const double smoothed  = check("smoothed", 0.105);
  const double cut_cells = check("cut cells", 0.075);
  deallog << "cut cells more accurate than smoothed: "
          << (cut_cells < smoothed ? "yes" : "no") << std::endl;
}
