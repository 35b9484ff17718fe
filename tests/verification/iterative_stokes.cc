// Checks the fluid's iterative Stokes solver (Fluid solver/Stokes solver =
// iterative: FGMRES on the scaled system, multigrid on the velocity block,
// scaled BFBt for the Schur complement) against the direct solver on the
// same scenes: the answers agree, and the preconditioner and the loose
// contact iterates keep the iterations per time step low.
//
// - The axisymmetric sphere with one level of refinement at its surface
//   (hanging nodes, a mesh that follows the surface) through a short
//   compression, hold and slow release (the plate lets go of the sample):
//   the two solvers agree within 2.1e-6 of the peak force (4.4e-6 on two
//   ranks; bound 5e-5).
// - A 3D octant of a cylinder on cells of R/4, the first 3 s of the
//   compression, the scene the iterative solver is for.  Here the answers
//   agree only to 0.034 % of the peak force and 1.0e-5 of the height
//   (0.11 % and 2.7e-5 on two ranks; bounds 1 % and 2e-4): on this coarse
//   mesh a few surface points sit within rounding of a plate's face, and
//   the solver's tolerance decides on which side they land (tightening it
//   to 1e-10 and 1e-12 moved the force by as much, in both directions).
//
// The FGMRES iterations per time step are bounded, a guard of the
// preconditioner's quality and of the loose contact iterates: measured
// means 47 in 3D (bound 80; 66 when a step's first solve was always to
// the tolerance, 120 when every contact iterate was) and 169 in the
// axisymmetric scene (bound 250; 206 and 329), where the single multigrid
// cycle on the pressure Laplacian costs more iterations than in 3D (the
// direct solver is the one for 2D).  The iterative solver makes more
// Stokes solves than the direct one in the axisymmetric scene (59 against
// 43): a loose iterate can move a point that the next one moves back, and
// the set of pushed points is confirmed by a solve to the tolerance.

#include "verification_tools.h"

#include <fstream>
#include <numeric>

using namespace dealii;

namespace
{
  const std::string octant_cylinder = R"(
      set Model = fluid
      set Dimension = 3
      subsection Geometry
        set Shape = cylinder
        set Radius = 100e-6
        set Height = 200e-6
        set Symmetry = octant
        set Global refinement = 0
        set Box width = 2
      end
      subsection Fluid solver
        set Ambient viscosity = 1
      end
      subsection Loading
        set End time = 3
      end
      subsection Output
        set Write fields = true
      end
    )";

  const std::string refined_sphere = R"(
      set Model = fluid
      set Dimension = 2
      subsection Geometry
        set Shape = sphere
        set Radius = 110e-6
        set Symmetry = axisymmetric
        set Global refinement = 1
        set Box width = 3
      end
      subsection Fluid solver
        set Ambient viscosity = 1
        set Interface refinement = 1
      end
      subsection Loading
        set Compression time = 6
        set Hold time = 3
        set Release = slow
        set End time = 15
      end
      subsection Time stepping
        set Time step = 1
      end
      subsection Output
        set Write fields = true
      end
    )";

  double
  column_sum(const Spheroid::IO::StatisticsData &statistics,
             const std::string                  &name)
  {
    const std::vector<double> &values = statistics.column(name);
    return std::accumulate(values.begin(), values.end(), 0.);
  }

  void
  compare(const std::string &name,
          const std::string &scene,
          const double       agreement_bound,
          const double       iteration_bound)
  {
    deallog << name << std::endl;
    const Spheroid::IO::StatisticsData direct = Testing::run_scene(
      scene + "set Output directory = " + name + "-direct\n");
    const Spheroid::IO::StatisticsData iterative = Testing::run_scene(
      scene + "set Output directory = " + name + "-iterative\n" +
      "subsection Fluid solver\n set Stokes solver = iterative\nend\n");

    const std::vector<double> &force = direct.column("force");
    AssertThrow(iterative.column("time") == direct.column("time"),
                ExcMessage("The two runs took different steps."));
    const double peak = *std::max_element(force.begin(), force.end());
    Testing::check_below("max |force difference| / peak force",
                         Testing::max_difference(iterative.column("force"),
                                                 force,
                                                 peak),
                         agreement_bound);
    Testing::check_below("max |section force difference| / peak force",
                         Testing::max_difference(iterative.column(
                                                   "section_force"),
                                                 direct.column("section_force"),
                                                 peak),
                         agreement_bound);
    const double initial_height = direct.column("height").front();
    Testing::check_below("max |height difference| / initial height",
                         Testing::max_difference(iterative.column("height"),
                                                 direct.column("height"),
                                                 initial_height),
                         agreement_bound / 50);
    // Per time step, not per solve: the loose contact iterates make the
    // mean per solve small without saying how much a step costs.
    const double steps = iterative.column("time").size() - 1;
    Testing::check_below("FGMRES iterations per time step",
                         column_sum(iterative, "krylov_iterations") / steps,
                         iteration_bound);
  }
} // namespace

int
main(int argc, char **argv)
{
  // Also run on two ranks (iterative_stokes.mpirun=2.output): the blocks
  // and the multigrid on distributed matrices.  Rank 0 writes the output.
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool writer = (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0);
  std::ofstream logfile(writer ? "output" : "output.other_rank");
  deallog.attach(logfile);
  deallog.depth_console(0);

  compare("refined-sphere", refined_sphere, 5e-5, 250);
  compare("octant-cylinder", octant_cylinder, 1e-2, 80);
}
