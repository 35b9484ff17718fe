// Checks the axisymmetric fluid (Geometry/Symmetry = axisymmetric: hoop
// rate v_r/r in D, div v and the tensors' update, weight 2 pi r): a cylinder
// between frictionless plates against the exact homogeneous solution of the
// fluid law (uniaxial compression of the 3D law) through the compression
// and the hold (96 s), on cells of R/16.
//
// The bounds are guards of this coarse mesh, not the accuracy the fluid
// issue asks for (2 %, checked with refinement at the surface in
// homogeneous_fluid_refined):
// - the first 12 s (18 % of the height), 2 % of the force at 12 s: it
//   guards the hoop terms (dropping v_r/r from div v or D changes the force
//   by far more); measured 1.5 %;
// - the whole run, 4.5 % of the peak (measured 3.7 %, late in the
//   compression), and the force at the end of the hold, where only the
//   spring is left, 7 % low at most (measured 5.9 %; with the continuous
//   pressure of Taylor-Hood it was 11.7 %; the error is first order in the
//   size of the cells at the surface, doc/fluid-model.md).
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
  deallog << "axisymmetric fluid cylinder, compression and hold" << std::endl;
  const Testing::HomogeneousComparison run =
    Testing::run_homogeneous(R"(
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
        set End time = 96
      end
      subsection Output
        set Write fields = false
      end
    )",
                             false,
                             numbers::PI * R * R);
  const std::vector<double> &times  = run.statistics.column("time");
  const std::vector<double> &force  = run.statistics.column("force");
  const std::vector<double> &height = run.statistics.column("height");
  const std::vector<double> &exact  = run.exact_force;

  // The first 12 s, against the exact force at 12 s.
  const unsigned int n_early =
    std::upper_bound(times.begin(), times.end(), 12 + 1e-9) - times.begin();
  const std::vector<double> early_force(force.begin(), force.begin() + n_early),
    early_exact(exact.begin(), exact.begin() + n_early);
  Testing::check_below("max force error in the first 12 s / force at 12 s",
                       Testing::max_difference(early_force,
                                               early_exact,
                                               early_exact.back()),
                       2e-2);

  const double peak = *std::max_element(exact.begin(), exact.end());
  Testing::check_below("max force error / peak force",
                       Testing::max_difference(force, exact, peak),
                       4.5e-2);
  Testing::check_below("force deficit at 96 s",
                       1 - force.back() / exact.back(),
                       7e-2);
  Testing::check_below("max height error / initial height",
                       Testing::max_difference(height,
                                               run.exact_height,
                                               run.initial_height),
                       2e-2);
  Testing::check_volume_kept(run.statistics, 1e-3);
  Testing::check_section_force(run.statistics, 1e-2);
}
