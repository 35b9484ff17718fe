// Checks the fluid's level set alone (transport with SUPG, volume
// correction, reinitialisation), driven by a prescribed velocity instead of
// the flow: a disk translated by 8 cells and an ellipse turned by 90
// degrees in a rigid rotation keep their volume and their shape.  Reported
// on the screen and bounded here: the initial area against the exact one,
// the volume change, the largest distance of
// the computed surface from the exact one (in cells), and the largest error
// of phi as a signed distance within three cells of the surface.
//
// Measured (cells of R/16, Crank-Nicolson): the initial area within 7e-12
// (the disk) and 1.1e-8 (the ellipse, whose phi is not a distance: the
// volume correction's Newton converges linearly there) of the exact one;
// the disk ends 0.011 cells off its exact surface, phi within 0.018 cells
// of the distance; the ellipse 0.15 and 0.17 cells.  With implicit Euler
// the ellipse ends 0.66 cells off, nearly all of it the scheme's damping of
// a shape that turns (0.43 with half the step, 0.30 with a quarter,
// measured before the exact initial area); that case is kept as a
// reference.  With one level of refinement along the surface (Interface
// refinement = 1, adapted after every step) the translated disk is 0.010
// of the finer cells off, phi 0.023.

#include <spheroid/fluid/fluid_model.h>

#include <deal.II/base/function.h>

#include "verification_tools.h"

#include <fstream>

using namespace dealii;

namespace
{
  const double R     = 100e-6;
  const double cell  = R / 16; // Global refinement = 2
  const double speed = 5e-6;   // [m/s]

  /// Translation with constant velocity (speed, 0).
  class Translation : public Function<2>
  {
  public:
    Translation()
      : Function<2>(2)
    {}
    double
    value(const Point<2> &, const unsigned int component) const override
    {
      return component == 0 ? speed : 0.;
    }
  };

  /// Signed distance to the disk of radius R centred at (speed t, 0).
  class TranslatedDisk : public Function<2>
  {
  public:
    explicit TranslatedDisk(const double t)
      : centre(speed * t, 0)
    {}
    double
    value(const Point<2> &x, const unsigned int) const override
    {
      return x.distance(centre) - R;
    }

  private:
    const Point<2> centre;
  };

  /// Rigid rotation about the origin with angular velocity omega.
  class Rotation : public Function<2>
  {
  public:
    explicit Rotation(const double omega)
      : Function<2>(2)
      , omega(omega)
    {}
    double
    value(const Point<2> &x, const unsigned int component) const override
    {
      return component == 0 ? -omega * x[1] : omega * x[0];
    }

  private:
    const double omega;
  };

  /// Distance to the ellipse with semi-axes a (along x) and c, turned by
  /// angle, to first order near it: f / |grad f| with f = rho - 1.
  class TurnedEllipse : public Function<2>
  {
  public:
    TurnedEllipse(const double a, const double c, const double angle)
      : a(a)
      , c(c)
      , angle(angle)
    {}
    double
    value(const Point<2> &x, const unsigned int) const override
    {
      // Back to the ellipse's own frame.
      const double u   = std::cos(angle) * x[0] + std::sin(angle) * x[1];
      const double v   = -std::sin(angle) * x[0] + std::cos(angle) * x[1];
      const double rho = std::sqrt(u * u / (a * a) + v * v / (c * c));
      const double gradient =
        std::sqrt(u * u / std::pow(a, 4) + v * v / std::pow(c, 4)) / rho;
      return (rho - 1) / gradient;
    }

  private:
    const double a, c, angle;
  };

  std::string
  scene(const std::string &shape,
        const double       height,
        const std::string &name,
        const std::string &transport  = "Crank-Nicolson",
        const unsigned int refinement = 0,
        const double       band_width = 3)
  {
    return R"(
      set Model = fluid
      set Dimension = 2
      subsection Geometry
        set Shape = )" +
           shape + R"(
        set Radius = 100e-6
        set Height = )" +
           std::to_string(height) + R"(
        set Symmetry = full
        set Global refinement = 2
        set Box width = 2
        set Box margin = 1
      end
      subsection Fluid solver
        set Transport scheme = )" +
           transport + R"(
        set Interface refinement = )" +
           std::to_string(refinement) + R"(
        set Interface refinement width = )" +
           std::to_string(band_width) + R"(
      end
      subsection Output
        set Write fields = false
      end
      set Output directory = )" +
           name + "\n";
  }

  /// Checks that the sample of @p prm_text starts with the area @p area,
  /// moves it with @p velocity for @p n_steps steps of @p dt and checks it
  /// against @p exact at the end (errors in cells of size @p h); returns
  /// the mesh's band of refinement at the end.
  Spheroid::Fluid::FluidModel<2>::SurfaceBand
  check_motion(const std::string &what,
               const std::string &prm_text,
               const double       area,
               const Function<2> &velocity,
               const unsigned int n_steps,
               const double       dt,
               const Function<2> &exact,
               const double       surface_bound,
               const double       level_set_bound,
               const double       h = cell)
  {
    deallog << what << std::endl;
    ParameterHandler prm;
    Testing::parse(prm, prm_text);
    Spheroid::Simulator<2> simulator(prm, MPI_COMM_WORLD);
    simulator.setup();
    auto &fluid =
      dynamic_cast<Spheroid::Fluid::FluidModel<2> &>(simulator.physics_model());
    const double initial_volume = fluid.sample_volume();
    // The interpolated signed distance alone starts a convex shape a little
    // small; the initial volume correction gives it its area.
    Testing::check_below("|initial area / exact area - 1|",
                         std::abs(initial_volume / area - 1),
                         1e-6);
    for (unsigned int step = 0; step < n_steps; ++step)
      fluid.move_sample(velocity, dt);
    Testing::check_below("|volume change|",
                         std::abs(fluid.sample_volume() / initial_volume - 1),
                         1e-6);
    Testing::check_below("surface error / cell",
                         fluid.surface_error(exact) / h,
                         surface_bound);
    Testing::check_below("signed-distance error within 3 cells / cell",
                         fluid.level_set_error(exact, 3 * h) / h,
                         level_set_bound);
    return fluid.surface_band();
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                    logfile("output");
  deallog.attach(logfile);
  deallog.depth_console(0);

  // 50 um (8 cells) in 20 steps of 0.4 cells.
  const double dt = 0.5;
  check_motion("disk translated by 8 cells",
               scene("ellipse", 2 * R, "translation"),
               numbers::PI * R * R,
               Translation(),
               20,
               dt,
               TranslatedDisk(20 * dt),
               0.05,
               0.05);

  // The same with one more level of cells near the surface, adapted after
  // every step: the band follows the disk, refining ahead and coarsening
  // behind it, and the fields go over to each new mesh (errors in the
  // finer cells, R/32; the step is the same, 0.8 of them).
  const auto translate_refined = [&](const std::string &what,
                                     const std::string &name,
                                     const double       band_width) {
    const auto band = check_motion(
      what,
      scene("ellipse", 2 * R, name, "Crank-Nicolson", 1, band_width),
      numbers::PI * R * R,
      Translation(),
      20,
      dt,
      TranslatedDisk(20 * dt),
      0.05,
      0.05,
      cell / 2);
    // However narrow the band, the surface must stay in its finest cells.
    Testing::check_below("cut cells coarser than the finest",
                         band.n_coarse_cut,
                         0.5);
    return band.n_cells;
  };
  const unsigned int wide_band_cells =
    translate_refined("disk translated by 8 cells, refined along its surface",
                      "translation-refined",
                      3);

  // The same on the narrowest band the entry allows (refined within half
  // a cell of the surface, coarsened beyond three): the surface moves 0.8
  // of the finest cells a step and must still find them refined ahead.
  const unsigned int narrow_band_cells =
    translate_refined("disk translated by 8 cells, refined along a narrow band",
                      "translation-narrow",
                      0.5);
  Testing::check_below("narrow band's cells / wide band's cells",
                       1. * narrow_band_cells / wide_band_cells,
                       0.9);

  // A quarter turn of the ellipse 100 um x 60 um in 40 steps (its tip
  // moves 0.6 cells a step).
  const double omega = numbers::PI / 2 / (40 * dt);
  check_motion("ellipse turned by 90 degrees",
               scene("ellipse", 120e-6, "rotation"),
               numbers::PI * R * 60e-6,
               Rotation(omega),
               40,
               dt,
               TurnedEllipse(R, 60e-6, numbers::PI / 2),
               0.25,
               0.25);
  check_motion("ellipse turned by 90 degrees, implicit Euler",
               scene("ellipse", 120e-6, "rotation-euler", "implicit Euler"),
               numbers::PI * R * 60e-6,
               Rotation(omega),
               40,
               dt,
               TurnedEllipse(R, 60e-6, numbers::PI / 2),
               0.75,
               0.75);
}
