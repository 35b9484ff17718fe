// Checks the axisymmetric solid (Geometry/Symmetry = axisymmetric: the r-z
// half-plane with the hoop stretch r/R and the weight 2 pi R):
// 1. a cylinder between frictionless plates against the exact homogeneous
//    solution of the 3D law over the whole protocol, both releases (force
//    within 0.5 % of the peak, height within 0.5 %, volume to 0.1 %);
// 2. the paper's sphere against the 3D octant over the whole slow-release
//    protocol: force within 1 % of the peak force, height within 1 % of the
//    initial height at every row.

#include "verification_tools.h"

#include <fstream>

using namespace dealii;

const std::string cylinder_scene = R"(
  set Dimension = 2
  subsection Geometry
    set Shape = cylinder
    set Symmetry = axisymmetric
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

// The paper's sphere (radius 110 um, compression to 49 %, slow release) on
// the 3D octant mesh of prm/paper-solid-slow-release.prm (109 cells, peak
// force within 0.4 % of a 683-cell mesh, doc/benchmarks.md), and on an
// axisymmetric mesh two levels finer, so that the difference is mostly the
// octant's own discretisation error.
const std::string sphere_scene = R"(
  subsection Geometry
    set Shape = sphere
    set Radius = 110e-6
    set Contact refinement levels = 1
    set Contact refinement radius = 0.6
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

  const double R = 100e-6;
  for (const std::string release : {"slow", "instantaneous"})
    {
      deallog << "axisymmetric cylinder, " << release << " release"
              << std::endl;
      Testing::check_homogeneous_run(
        cylinder_scene + "set Output directory = cylinder-" + release +
          "\nsubsection Loading\n set Release = " + release + "\nend\n",
        false,
        numbers::PI * R * R,
        5e-3,
        5e-3);
    }

  deallog << "paper sphere, axisymmetric against 3D octant" << std::endl;
  const Spheroid::IO::StatisticsData axisymmetric =
    Testing::run_scene(sphere_scene + R"(
      set Dimension = 2
      set Output directory = sphere-axisymmetric
      subsection Geometry
        set Symmetry = axisymmetric
        set Global refinement = 3
      end
    )");
  const Spheroid::IO::StatisticsData octant =
    Testing::run_scene(sphere_scene + R"(
      set Dimension = 3
      set Output directory = sphere-octant
      subsection Geometry
        set Symmetry = octant
        set Global refinement = 1
      end
    )");
  const std::vector<double> &times = axisymmetric.column("time");
  const std::vector<double>  octant_force =
    Testing::interpolate(octant.column("time"), octant.column("force"), times);
  const std::vector<double> octant_height =
    Testing::interpolate(octant.column("time"), octant.column("height"), times);
  const std::vector<double> &force = axisymmetric.column("force");
  const double peak = *std::max_element(force.begin(), force.end());
  for (unsigned int i = 0; i < times.size(); i += 24)
    std::cout << "  t = " << times[i] << ": force " << force[i] << " octant "
              << octant_force[i] << ", height "
              << axisymmetric.column("height")[i] << " octant "
              << octant_height[i] << std::endl;
  Testing::check_below("max force difference / peak force",
                       Testing::max_difference(force, octant_force, peak),
                       1e-2);
  Testing::check_below("max height difference / initial height",
                       Testing::max_difference(axisymmetric.column("height"),
                                               octant_height,
                                               220e-6),
                       1e-2);
  Testing::check_below(
    "max |volume change|",
    Testing::max_difference(axisymmetric.column("volume_change"),
                            std::vector<double>(times.size(), 0.),
                            1.),
    1e-3);
}
