// Checks the axisymmetric fluid (Geometry/Symmetry = axisymmetric: hoop
// rate v_r/r in D, div v and the tensors' update, weight 2 pi r): a cylinder
// between frictionless plates against the exact homogeneous solution of the
// fluid law (uniaxial compression of the 3D law) over the first 12 s of the
// compression (18 % of the height), on cells of R/16.
//
// The bound, 4 % of the force at 12 s, guards the hoop terms (dropping v_r/r
// from div v or D changes the force by far more) and is not the accuracy
// the fluid issue asks for (2 %): the error is 3.3 % here and 2.1 % on
// R/32, from steps where the surface at a plate crosses a row of vertices,
// the same as in planar flow (doc/fluid-model.md).
//
// It also checks the paper's eq. 21, the stress -p I + tau integrated over
// the mid-plane section (column section_force), against the plates'
// reaction (column force): two independent measures of one force.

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

  const double R = 100e-6;
  deallog << "axisymmetric fluid cylinder, compression" << std::endl;
  const Spheroid::IO::StatisticsData statistics =
    Testing::check_homogeneous_run(R"(
      set Model = fluid
      set Dimension = 2
      set Output directory = cylinder
      subsection Geometry
        set Shape = cylinder
        set Radius = 100e-6
        set Height = 200e-6
        set Symmetry = axisymmetric
        set Global refinement = 2
        set Box width = 2
      end
      subsection Fluid solver
        set Ambient viscosity = 10
      end
      subsection Loading
        set End time = 12
      end
      subsection Output
        set Write fields = false
      end
    )",
                                   false,
                                   numbers::PI * R * R,
                                   4e-2,
                                   2e-2);
  const std::vector<double> &force = statistics.column("force");
  Testing::check_below(
    "max |section force - force| / largest force",
    Testing::max_difference(statistics.column("section_force"),
                            force,
                            *std::max_element(force.begin(), force.end())),
    1e-2);
}
