// Checks the planar (plane-strain) fluid: a rectangle 200 um wide and
// 200 um high between frictionless plates, the quadrant x, z >= 0, through
// the whole protocol (compression to 36 s, hold to 96 s, slow release to
// 132 s) against the exact homogeneous solution of the fluid law in plane
// strain (the dashpot's vertical stress is 4 eta_s e there, 3 eta_s e in
// 3D).
//
// The mesh is R/16 with one level of refinement at the surface, dt = 0.5 s
// (about 3 minutes).  The bounds guard this mesh; measured (and asserted):
// - the largest force error 3.2 % of the peak, at the end of the
//   compression (4 %); the force at the end of the hold, where only the
//   spring is left, 4.7 % low (6 %);
// - heights within 2.3 % of the initial height (3 %): in the free recovery
//   the sample runs up to 4 um ahead of the exact one, on every mesh tried;
// - eq. 21 within 0.3 % of the largest force (1 %), the area within 2e-5.
// The error is first order in the size of the surface's cells: with two
// levels and dt = 0.25 s the largest force error is 1.7 % of the peak
// (doc/fluid-model.md; 16 minutes, too long for the suite).

#include "verification_tools.h"

#include <fstream>

using namespace dealii;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                    logfile("output");
  deallog.attach(logfile);
  deallog.depth_console(0);

  const double W0 = 200e-6;
  deallog << "planar fluid rectangle, R/16 and one level at the surface"
          << std::endl;
  const Testing::HomogeneousComparison run   = Testing::run_homogeneous(R"(
      set Model = fluid
      set Dimension = 2
      set Output directory = rectangle
      subsection Geometry
        set Shape = rectangle
        set Radius = 100e-6
        set Height = 200e-6
        set Symmetry = octant
        set Global refinement = 2
        # The rectangle widens to 2.2 times its width at 49 % compression.
        set Box width = 3
      end
      subsection Fluid solver
        set Ambient viscosity = 0.1
        set Interface refinement = 1
      end
      subsection Loading
        set Release = slow
        set End time = 132
      end
      subsection Output
        set Write fields = false
      end
    )",
                                                                      true,
                                                                      W0);
  const std::vector<double>           &force = run.statistics.column("force");
  const std::vector<double>           &exact = run.exact_force;
  const std::vector<double>           &times = run.statistics.column("time");
  const double peak = *std::max_element(exact.begin(), exact.end());
  std::cout << "  rows: " << times.size() << std::endl;
  Testing::check_below("max force error / peak force",
                       Testing::max_difference(force, exact, peak),
                       4e-2);
  const unsigned int end_of_hold =
    std::lower_bound(times.begin(), times.end(), 96 - 1e-9) - times.begin();
  Testing::check_below("force deficit at 96 s",
                       1 - force[end_of_hold] / exact[end_of_hold],
                       6e-2);
  Testing::check_below("max height error / initial height",
                       Testing::max_difference(run.statistics.column("height"),
                                               run.exact_height,
                                               run.initial_height),
                       3e-2);
  Testing::check_volume_kept(run.statistics, 1e-3, "max |area change|");
  Testing::check_section_force(run.statistics, 1e-2);
}
