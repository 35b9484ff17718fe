// Checks the switchable physics of subsection Physics (gravity, surface
// tension), each where it is negligible and where it matters:
//
// - gravity on a neutrally buoyant sample changes nothing, for both models
//   (on and off agree to 1e-6 of the peak force);
// - a denser sample settles on the lower plate: the lower plate carries its
//   weight less the buoyancy, (rho_s - rho_a) g V, the upper plate nothing,
//   and the sample's top sinks (the solid: a cylinder; the fluid: a
//   sphere);
// - surface tension on a drop at rest (no plates) gives the Laplace
//   pressure jump, gamma / R for a disk in planar flow and 2 gamma / R for
//   an axisymmetric sphere (the spurious currents are printed), and a
//   slightly prolate Newtonian drop relaxes at the rate of Taylor and
//   Rallison;
// - inertia at the paper's Reynolds number changes nothing; a dense drop
//   released from rest starts with its added-mass acceleration.

#include "drop_tools.h"
#include "verification_tools.h"

#include <fstream>

using namespace dealii;

namespace
{
  const std::string solid_cylinder = R"(
      set Model = solid
      set Dimension = 2
      subsection Geometry
        set Shape = cylinder
        set Radius = 100e-6
        set Height = 200e-6
        set Symmetry = axisymmetric
        set Global refinement = 1
      end
      subsection Output
        set Write fields = false
      end
    )";

  const std::string fluid_sphere = R"(
      set Model = fluid
      set Dimension = 2
      subsection Geometry
        set Shape = sphere
        set Radius = 100e-6
        set Symmetry = axisymmetric
        set Global refinement = 1
        set Box width = 2
      end
      subsection Fluid solver
        set Ambient viscosity = 1
      end
      subsection Output
        set Write fields = false
      end
    )";

  // A drop far from the box's faces, on cells of R/16 (no plates).
  const std::string free_drop = fluid_sphere + R"(
      subsection Geometry
        set Global refinement = 2
        set Box width = 3
        set Box margin = 2
      end
    )";

  // Paper loading for 6 s.
  const std::string short_compression = R"(
      subsection Loading
        set End time = 6
      end
    )";

  // The plates stay where they start, touching the sample.
  const std::string plates_at_rest = R"(
      subsection Loading
        set Plate speed = 0
        set Compression time = 1
        set Hold time = 100
        set Release = none
        set End time = 20
      end
    )";

  // No plates at all from the first step on.
  const std::string no_plates = R"(
      subsection Loading
        set Plate speed = 0
        set Compression time = 0
        set Hold time = 0
        set Release = instantaneous
        set End time = 2
      end
    )";

  double
  largest(const std::vector<double> &values)
  {
    return *std::max_element(values.begin(), values.end());
  }

  /// Gravity on a neutrally buoyant sample against gravity off.
  void
  check_neutral_buoyancy(const std::string &name, const std::string &scene)
  {
    deallog << name << ", neutrally buoyant" << std::endl;
    const auto off = Testing::run_scene(
      scene + short_compression + "set Output directory = " + name + "-off\n");
    const auto on = Testing::run_scene(scene + short_compression + R"(
        subsection Physics
          set Gravity = 9.81
          set Sample density = 1050
          set Ambient density = 1050
        end
      )" + "set Output directory = " + name +
                                       "-neutral\n");
    Testing::check_below("max |force on - force off| / peak force",
                         Testing::max_difference(on.column("force"),
                                                 off.column("force"),
                                                 largest(off.column("force"))),
                         1e-6);
  }

  /// A sample twice as dense as the medium, at rest between the plates.
  void
  check_settling(const std::string &name,
                 const std::string &scene,
                 const double       volume,
                 const double       weight_bound)
  {
    deallog << name << ", settling" << std::endl;
    const double               g = 90, rho_s = 2000, rho_a = 1000;
    const auto                 result = Testing::run_scene(scene + plates_at_rest + R"(
        subsection Material
          set Relaxation time = 1
        end
        subsection Physics
          set Gravity = 90
          set Sample density = 2000
          set Ambient density = 1000
        end
      )" + "set Output directory = " + name +
                                           "-settling\n");
    const double               weight = (rho_s - rho_a) * g * volume;
    const std::vector<double> &lower  = result.column("lower_plate_force");
    const std::vector<double> &upper  = result.column("force");
    const std::vector<double> &height = result.column("height");
    std::cout << "  weight " << weight << " N, lower plate at the end "
              << lower.back() << " N, upper " << upper.back()
              << " N, height change " << height.back() - height.front() << " m"
              << std::endl;
    Testing::check_below("|lower plate force / weight - 1| at the end",
                         std::abs(lower.back() / weight - 1),
                         weight_bound);
    Testing::check_below("|upper plate force| / weight at the end",
                         std::abs(upper.back()) / weight,
                         weight_bound);
    deallog << "the top sinks: "
            << (height.back() < height.front() ? "yes" : "no") << std::endl;
  }

  /// A drop at rest with surface tension gamma: its mean pressure against
  /// the Laplace pressure.
  void
  check_static_drop(const std::string &name,
                    const std::string &scene,
                    const double       laplace_pressure,
                    const double       bound)
  {
    deallog << name << ", static drop" << std::endl;
    const auto   result   = Testing::run_scene(scene + no_plates + R"(
        subsection Physics
          set Surface tension = 1e-3
        end
      )" + "set Output directory = " + name +
                                           "-drop\n");
    const double pressure = result.column("mean_sample_pressure").back();
    std::cout << "  mean pressure " << pressure << " Pa, Laplace "
              << laplace_pressure << " Pa, largest speed (spurious currents) "
              << result.column("max_sample_speed").back() << " m/s"
              << std::endl;
    Testing::check_below("|mean pressure / Laplace pressure - 1|",
                         std::abs(pressure / laplace_pressure - 1),
                         bound);
  }

  /// Friction: a bonded (sticking) incompressible elastic disc is stiffer
  /// in compression than a frictionless one by about 1 + 2 S^2, S the ratio
  /// of loaded to free surface, R / (2 H) (Gent and Lindley 1959; an
  /// approximation that thin-layer theory confirms for large S).
  void
  check_friction(const double bound)
  {
    deallog << "solid disc, sticking against frictionless" << std::endl;
    const std::string disc = R"(
      set Model = solid
      set Dimension = 2
      subsection Geometry
        set Shape = cylinder
        set Radius = 100e-6
        set Height = 50e-6
        set Symmetry = axisymmetric
        set Global refinement = 2
      end
      subsection Material
        set Alpha = 1
      end
      subsection Loading
        set Plate speed = 0.25e-6
        set Compression time = 1
        set Hold time = 1
        set Release = none
        set End time = 1
      end
      subsection Output
        set Write fields = false
      end
    )";
    const auto        frictionless =
      Testing::run_scene(disc + "set Output directory = disc-frictionless\n");
    const auto   sticking = Testing::run_scene(disc + R"(
        subsection Contact
          set Friction = sticking
        end
      )" + "set Output directory = disc-sticking\n");
    const double shape_factor = 100e-6 / (2 * 50e-6);
    const double ratio =
      sticking.column("force").back() / frictionless.column("force").back();
    std::cout << "  sticking / frictionless force " << ratio
              << ", 1 + 2 S^2 = " << 1 + 2 * shape_factor * shape_factor
              << std::endl;
    Testing::check_below("|ratio / (1 + 2 S^2) - 1|",
                         std::abs(
                           ratio / (1 + 2 * shape_factor * shape_factor) - 1),
                         bound);
  }

  /// Inertia at the paper's Reynolds number (about 1e-10) against
  /// creeping flow.
  void
  check_negligible_inertia()
  {
    deallog << "fluid, inertia at Re 1e-10" << std::endl;
    const auto off = Testing::run_scene(fluid_sphere + short_compression +
                                        "set Output directory = fluid-off\n");
    const auto on  = Testing::run_scene(fluid_sphere + short_compression + R"(
        subsection Physics
          set Inertia = true
        end
      )" + "set Output directory = fluid-inertia\n");
    Testing::check_below("max |force on - force off| / peak force",
                         Testing::max_difference(on.column("force"),
                                                 off.column("force"),
                                                 largest(off.column("force"))),
                         1e-6);
  }

  /// A drop twice as dense as a water-like medium, released from rest
  /// without plates: with inertia it starts with the acceleration of a
  /// sphere with its added mass, g (rho_s - rho_a) / (rho_s + rho_a / 2),
  /// while the step (1e-4 s) is short against the viscous time
  /// rho R^2 / eta = 1e-2 s (the viscous drag, growing with the boundary
  /// layer sqrt(eta t / rho) = R / 10 after one step, takes 10 % off). Creeping
  /// flow would have it at the Stokes settling speed at once, 2/3 (rho_s -
  /// rho_a) g R^2 / eta (1 + l) / (2 + 3 l) = 0.026 m/s unbounded (l = 1 the
  /// viscosity ratio), and without plates it has nothing to settle against (the
  /// program refuses that scene).
  void
  check_inertial_start(const double bound)
  {
    deallog << "fluid drop released from rest, with inertia" << std::endl;
    const auto   result = Testing::run_scene(free_drop + R"(
      set Output directory = drop-inertial
      subsection Fluid solver
        set Ambient viscosity = 1e-3
      end
      subsection Material
        set Young's modulus = 3e3
        set Alpha = 0
        set Relaxation time = 1e-6
      end
      subsection Physics
        set Gravity = 9.81
        set Sample density = 2000
        set Ambient density = 1000
        set Inertia = true
      end
      subsection Time stepping
        set Time step = 1e-4
      end
    )" + no_plates + R"(
      subsection Loading
        set End time = 3e-4
      end
    )");
    const double acceleration    = 9.81 * 1000 / (2000 + 500);
    const double stokes_speed    = 2. / 3 * 1000 * 9.81 * 1e-8 / 1e-3 * 2. / 5;
    const std::vector<double> &t = result.column("time");
    const std::vector<double> &u = result.column("sample_velocity");
    for (unsigned int i = 1; i < t.size(); ++i)
      std::cout << "  t = " << t[i] << " s: sample velocity " << u[i]
                << " m/s, added-mass estimate " << -acceleration * t[i]
                << std::endl;
    Testing::check_below("|velocity / (added-mass acceleration t) - 1| "
                         "after the first step",
                         std::abs(u[1] / (-acceleration * t[1]) - 1),
                         bound);
    deallog << "far below the Stokes settling speed: "
            << (std::abs(u[1]) < 0.1 * stokes_speed ? "yes" : "no")
            << std::endl;
  }

  /// A slightly prolate Newtonian drop in a medium of the same viscosity
  /// eta, relaxing to a sphere under surface tension gamma: its deformation
  /// D = (H - W) / (H + W) decays as exp(-t / t_D) with
  /// t_D = (eta R / gamma) (2 l + 3)(19 l + 16) / (40 (l + 1)) for the
  /// viscosity ratio l (Taylor 1932, Rallison 1984), 35 / 16 eta R / gamma
  /// at l = 1.  The sample is made Newtonian: no spring (Alpha = 0) and a
  /// Maxwell branch that relaxes in 1e-3 s, total viscosity
  /// (1 - Alpha) G0 lambda1 = 1 Pa s.
  void
  check_relaxing_drop(const double bound)
  {
    deallog << "axisymmetric Newtonian drop, relaxing" << std::endl;
    const double R = 100e-6, eta = 1, gamma = 1e-3;
    const double relaxation_time = 35. / 16 * eta * R / gamma;
    const auto   result = Testing::run_scene(free_drop + R"(
      set Output directory = relaxing-drop
      subsection Geometry
        set Shape = ellipsoid
        set Radius = 95.35e-6
        set Height = 220e-6
      end
      subsection Material
        set Young's modulus = 3e3
        set Alpha = 0
        set Relaxation time = 1e-3
        set Beta = 0.5
      end
      subsection Physics
        set Surface tension = 1e-3
      end
      subsection Time stepping
        set Time step = 0.01
      end
    )" + no_plates + R"(
      subsection Loading
        set End time = 0.3
      end
    )");
    const double rate   = Testing::deformation_decay_rate(result);
    const std::vector<double> D = Testing::drop_deformation(result);
    std::cout << "  D from " << D.front() << " to " << D.back()
              << ", decay rate " << rate << " /s, exact " << 1 / relaxation_time
              << " /s" << std::endl;
    Testing::check_below("|decay rate / exact - 1|",
                         std::abs(rate * relaxation_time - 1),
                         bound);
  }
} // namespace



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                    logfile("output");
  deallog.attach(logfile);
  deallog.depth_console(0);

  const double R = 100e-6, pi = numbers::PI;
  check_neutral_buoyancy("solid", solid_cylinder);
  check_neutral_buoyancy("fluid", fluid_sphere);
  check_settling("solid", solid_cylinder, pi * R * R * 2 * R, 1e-6);
  check_settling("fluid", fluid_sphere, 4. / 3 * pi * R * R * R, 2e-2);
  check_static_drop("planar fluid disk",
                    fluid_sphere + R"(
      subsection Geometry
        set Shape = disk
        set Symmetry = octant
        set Global refinement = 2
      end
    )",
                    1e-3 / R,
                    2e-2);
  check_static_drop("axisymmetric fluid sphere",
                    fluid_sphere + R"(
      subsection Geometry
        set Global refinement = 2
      end
    )",
                    2e-3 / R,
                    2e-2);
  check_relaxing_drop(7e-2);
  check_negligible_inertia();
  check_inertial_start(0.15);
  check_friction(5e-2);
}
