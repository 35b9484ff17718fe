// Checks the plane-strain solid over the whole compress/hold/release protocol
// against the exact solution of the same law for homogeneous compression of a
// rectangle between frictionless plates (Verification::HomogeneousCompression,
// an independent ODE integration), slow and instantaneous release: force per
// unit depth within 0.5 % of the peak, height within 0.5 %, area conserved to
// 0.1 %.  Then alpha = 1 against the closed-form elastic neo-Hookean force
// G0 (L^2 - 1/L^2) W0 / L, and a two-branch Prony series against the exact
// solution.

#include "verification_tools.h"

#include <fstream>

using namespace dealii;

const std::string rectangle_scene = R"(
  set Dimension = 2
  subsection Geometry
    set Shape = rectangle
    set Radius = 100e-6
    set Height = 200e-6
    set Global refinement = 1
  end
  subsection Contact
    set Penalty factor = 10000
  end
  subsection Output
    set Write fields = false
  end
)";

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                    logfile("output");
  deallog.attach(logfile);
  deallog.depth_console(0);

  const double W0 = 200e-6, H0 = 200e-6;
  for (const std::string release : {"slow", "instantaneous"})
    {
      deallog << "rectangle, " << release << " release" << std::endl;
      Testing::check_homogeneous_run(
        rectangle_scene + "set Output directory = rectangle-" + release +
          "\nsubsection Loading\n set Release = " + release + "\nend\n",
        true,
        W0,
        5e-3,
        5e-3);
    }

  deallog << "rectangle, Prony series 0.5:1, 0.3:10" << std::endl;
  Testing::check_homogeneous_run(rectangle_scene + R"(
      set Output directory = rectangle-prony
      subsection Material
        set Prony series = 0.5:1, 0.3:10
      end)",
                                 true,
                                 W0,
                                 5e-3,
                                 5e-3);

  deallog << "rectangle, alpha = 1" << std::endl;
  const Spheroid::IO::StatisticsData elastic =
    Testing::run_scene(rectangle_scene + R"(
      set Output directory = rectangle-elastic
      subsection Loading
        set Release = none
        set End time = 96
      end
      subsection Material
        set Alpha = 1
      end)");
  const double        G0 = 9e3 / 3;
  std::vector<double> neo_hookean;
  for (const double t : elastic.column("time"))
    {
      const double L = 1 - 3e-6 * std::min(t, 36.) / H0;
      neo_hookean.push_back(-G0 * (L * L - 1 / (L * L)) * W0 / L);
    }
  const double peak = *std::max_element(neo_hookean.begin(), neo_hookean.end());
  Testing::check_below("max force error / peak force",
                       Testing::max_difference(elastic.column("force"),
                                               neo_hookean,
                                               peak),
                       5e-3);
}
