// The fluid's accuracy over the whole protocol, the 2 % that the fluid
// issue asks for: the homogeneous cylinder between frictionless plates
// (axisymmetric, radius 100 um, height 200 um) through the compression to
// 36 s, the hold to 96 s and the slow release to 132 s, against the exact
// solution of the fluid's law.
//
// The fluid's error is first order in the size of the cells at the sample's
// surface and, at the end of the compression, in the time step
// (doc/fluid-model.md): R/16 cells in the bulk, two levels of refinement
// along the surface (R/64 there) and dt = 0.25 s.  Measured: the largest
// force error 1.3 % of the peak, at the end of the compression (asserted:
// 2 %; with dt = 0.5 s it is 2.3 %), 1.1 % at the end of the hold; heights
// within 0.35 % of the initial height (asserted: 1 %); eq. 21 within 0.4 %
// of the largest force (asserted: 1 %).  (Measured with at most 12 Stokes
// solves a step; with the present 20 the step to 99.75 s, which needs 15,
// is no longer cut, and the run has 529 rows instead of 531.)
//
// The ambient medium's viscosity is small here because in the slow release
// the medium that must flow into the opening gap between plate and sample
// pulls on the plate: with 10 Pa s that suction reached 14 % of the peak
// force, with 0.1 Pa s it is 0.2 %.  It takes about 8 minutes;
// verification/axisymmetric_fluid checks the same cylinder on the
// unrefined mesh in a fraction of that.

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
  deallog << "axisymmetric fluid cylinder, R/16 and two levels at the surface"
          << std::endl;
  const Spheroid::IO::StatisticsData statistics =
    Testing::check_homogeneous_run(R"(
      set Model = fluid
      set Dimension = 2
      set Output directory = cylinder-refined
      subsection Geometry
        set Shape = cylinder
        set Radius = 100e-6
        set Height = 200e-6
        set Symmetry = axisymmetric
        set Global refinement = 2
        set Box width = 2
      end
      subsection Fluid solver
        set Ambient viscosity = 0.1
        set Interface refinement = 2
      end
      subsection Loading
        set Release = slow
        set End time = 132
      end
      subsection Time stepping
        set Time step = 0.25
      end
      subsection Output
        set Write fields = false
      end
    )",
                                   false,
                                   numbers::PI * R * R,
                                   2e-2,
                                   1e-2);
  Testing::check_section_force(statistics, 1e-2);
}
