// Checks the 3D solid over the whole compress/hold/release protocol against
// the exact solution of the same law for homogeneous compression between
// frictionless plates (Verification::HomogeneousCompression, an independent
// ODE integration): a cylinder octant with slow and with instantaneous
// release, force within 0.5 % of the peak force, height within 0.5 %, volume
// conserved to 0.1 %.  Then alpha = 1 on a cube against the closed-form
// elastic neo-Hookean force G0 (L^2 - 1/L) A0 / L.

#include "verification_tools.h"

#include <fstream>

using namespace dealii;

const std::string cylinder_scene = R"(
  set Dimension = 3
  subsection Geometry
    set Shape = cylinder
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

  const double R    = 100e-6;
  const double area = numbers::PI * R * R;
  for (const std::string release : {"slow", "instantaneous"})
    {
      deallog << "cylinder, " << release << " release" << std::endl;
      Testing::check_homogeneous_run(
        cylinder_scene + "set Output directory = cylinder-" + release +
          "\nsubsection Loading\n set Release = " + release + "\nend\n",
        false,
        area,
        5e-3,
        5e-3);
    }

  // alpha = 1: no relaxation, the force follows the neo-Hookean spring.
  deallog << "cube, alpha = 1" << std::endl;
  const Spheroid::IO::StatisticsData elastic = Testing::run_scene(R"(
    set Dimension = 3
    set Output directory = cube-elastic
    subsection Geometry
      set Shape = cube
      set Radius = 100e-6
      set Height = 200e-6
      set Global refinement = 0
    end
    subsection Loading
      set Release = none
      set End time = 96
    end
    subsection Material
      set Alpha = 1
    end
    subsection Contact
      set Penalty factor = 10000
    end
    subsection Output
      set Write fields = false
    end
  )");
  const double                       G0 = 9e3 / 3, A0 = 4 * R * R, H0 = 2 * R;
  std::vector<double>                neo_hookean;
  for (const double t : elastic.column("time"))
    {
      const double L = 1 - 3e-6 * std::min(t, 36.) / H0;
      neo_hookean.push_back(G0 * (L * L - 1 / L) * -A0 / L);
    }
  const double peak = *std::max_element(neo_hookean.begin(), neo_hookean.end());
  Testing::check_below("max force error / peak force",
                       Testing::max_difference(elastic.column("force"),
                                               neo_hookean,
                                               peak),
                       5e-3);
}
