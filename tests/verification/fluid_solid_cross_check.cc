// The cross-check of the two models (doc/verification.md): with Beta = 0
// the fluid's law (a neo-Hookean spring G_inf (B - I) and an
// upper-convected Maxwell branch (1 - alpha) G0 (A1 - I)) is the solid's
// (the same spring and a Maxwell branch of modulus (1 - alpha) G0 with an
// exact exponential update), written in Eulerian instead of Lagrangian
// form.  So on one scene the fluid on its box and the solid on its body
// mesh must give the same force and height through the whole protocol:
// two independent discretisations of one problem.
//
// Scenes: the paper's (a sphere of radius 110 um, axisymmetric: the whole
// 3D sample) and a planar 2D disk (a quadrant), compress, hold and slow
// release, each model on its default mesh, the fluid with one level of
// refinement at the surface for the disk.  Bounds: the issue's 2 % of the
// peak force for the force, 1 % of the initial height for the height.

#include "verification_tools.h"

#include <fstream>

using namespace dealii;

namespace
{
  /// Runs @p scene with both models and compares the fluid's force and
  /// height with the solid's (at the solid's rows).
  void
  compare_models(const std::string &name,
                 const std::string &scene,
                 const std::string &fluid_only,
                 const std::string &solid_only)
  {
    deallog << name << std::endl;
    const auto                 solid = Testing::run_scene(scene + solid_only +
                                          "set Model = solid\n"
                                                          "set Output directory = " +
                                          name + "-solid\n");
    const auto                 fluid = Testing::run_scene(scene + fluid_only +
                                          "set Model = fluid\n"
                                                          "set Output directory = " +
                                          name + "-fluid\n");
    const std::vector<double> &times = solid.column("time");
    const std::vector<double> &force = solid.column("force");
    const double peak = *std::max_element(force.begin(), force.end());
    Testing::check_below(
      "max |fluid - solid force| / peak force",
      Testing::max_difference(Testing::interpolate(fluid.column("time"),
                                                   fluid.column("force"),
                                                   times),
                              force,
                              peak),
      2e-2);
    Testing::check_below(
      "max |fluid - solid height| / initial height",
      Testing::max_difference(Testing::interpolate(fluid.column("time"),
                                                   fluid.column("height"),
                                                   times),
                              solid.column("height"),
                              solid.column("height").front()),
      1e-2);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                    logfile("output");
  deallog.attach(logfile);
  deallog.depth_console(0);

  const std::string material = R"(
    subsection Material
      set Young's modulus = 9e3
      set Poisson's ratio = 0.5
      set Alpha           = 0.2
      set Relaxation time = 10
      set Beta            = 0
    end
    subsection Loading
      set Plate speed      = 3e-6
      set Compression time = 36
      set Hold time        = 60
      set Release          = slow
      set End time         = 132
    end
    subsection Fluid solver
      set Ambient viscosity = 1
    end
    subsection Output
      set Write fields = false
    end
  )";

  compare_models("paper scene, axisymmetric",
                 material + R"(
                   set Dimension = 2
                   subsection Geometry
                     set Shape    = sphere
                     set Radius   = 110e-6
                     set Symmetry = axisymmetric
                   end
                 )",
                 R"(
                   subsection Geometry
                     set Global refinement = 2
                     set Box width         = 3
                     set Box margin        = 0.25
                   end
                 )",
                 R"(
                   subsection Geometry
                     set Global refinement         = 2
                     set Contact refinement levels = 1
                     set Contact refinement radius = 0.6
                   end
                 )");

  compare_models("disk, planar",
                 material + R"(
                   set Dimension = 2
                   subsection Geometry
                     set Shape             = disk
                     set Radius            = 100e-6
                     set Global refinement = 2
                   end
                 )",
                 R"(
                   subsection Fluid solver
                     set Interface refinement = 1
                   end
                 )",
                 "");
}
