// Checks Geometry/Shape = doublet (source/geometry/doublet.cc) against
// Hopper's closed form, computed here independently: for two coalescing
// cylinders of radius a0 the shape is the image of the unit circle under
// w = A zeta / (1 - nu^2 zeta^2), A = R_f (1 - nu^4) / sqrt(1 + nu^4),
// R_f = sqrt(2) a0, with real part z and imaginary part r; its neck
// half-width n = R_f (1 - nu^2) / sqrt(1 + nu^4) gives s = nu^2 as the
// smaller root of (1 - q) s^2 - 2 s + (1 - q) = 0, q = (n / R_f)^2.  With
// a0 = Radius = 100 um and an Initial neck radius of 20 um:
//  - the signed distance vanishes on the boundary points w(e^(i theta)),
//    at the neck (r = n, z = 0) and at the tips (r = 0, z = +-A/(1 - s)),
//    planar, axisymmetric and in 3D (turned about the axis);
//  - points moved along the outward normal by +-0.1 um (less than the
//    smallest radius of curvature, 0.2 um at the neck) are at +-0.1 um;
//  - the height is the length 2 A / (1 - s); the volume is pi R_f^2
//    (planar; the family keeps its area) and, of revolution,
//    pi int r^2 dz by Simpson's rule on the parametrisation;
//  - the fluid's box mesh around it: Box margin Radius beyond the tips and
//    Box width Radius sideways, in coarse cells of Radius / 4; and at every
//    vertex of the refined mesh the signed distance agrees with the
//    distance to a 20000-gon of the boundary (within twice the polygon's
//    largest deviation from the curve) and its even-odd inside test.

#include <deal.II/base/logstream.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_tools.h>

#include <spheroid/geometry/sample_geometry.h>

#include <cmath>
#include <complex>
#include <fstream>
#include <string>
#include <vector>

#include "check_tools.h"

using namespace dealii;
using Spheroid::Geometry::SampleGeometry;
using UnitTest::check;
using Complex = std::complex<double>;

namespace
{
  const double a0   = 100e-6;
  const double neck = 20e-6;
  const double R_f  = std::sqrt(2.) * a0;

  /// nu^2 and A of the shape with the given neck.
  std::pair<double, double>
  hopper_parameters()
  {
    const double q = std::pow(neck / R_f, 2);
    const double s = (1 - std::sqrt(1 - (1 - q) * (1 - q))) / (1 - q);
    return {s, R_f * (1 - s * s) / std::sqrt(1 + s * s)};
  }

  Complex
  boundary(const double theta)
  {
    const auto [s, A]  = hopper_parameters();
    const Complex zeta = std::polar(1., theta);
    return A * zeta / (1. - s * zeta * zeta);
  }

  Complex
  outward_normal(const double theta)
  {
    const double  h = 1e-7;
    const Complex t = (boundary(theta + h) - boundary(theta - h)) / (2 * h);
    return Complex(t.imag(), -t.real()) / std::abs(t);
  }

  template <int dim>
  SampleGeometry<dim>
  doublet(const std::string &symmetry)
  {
    ParameterHandler prm;
    SampleGeometry<3>::declare_parameters(prm);
    prm.parse_input_from_string("subsection Geometry\n"
                                "  set Shape               = doublet\n"
                                "  set Radius              = 100e-6\n"
                                "  set Initial neck radius = 20e-6\n"
                                "  set Symmetry            = " +
                                symmetry +
                                "\n"
                                "  set Global refinement   = 2\n"
                                "end\n");
    SampleGeometry<dim> geometry;
    geometry.parse_parameters(prm);
    return geometry;
  }

  /// The point at radius r and height z, turned by @p azimuth about z.
  template <int dim>
  Point<dim>
  at(const double r, const double z, const double azimuth = 0)
  {
    Point<dim> x;
    x[0] = r * std::cos(azimuth);
    if (dim == 3)
      x[1] = r * std::sin(azimuth);
    x[dim - 1] = z;
    return x;
  }

  template <int dim>
  void
  check_distance(const SampleGeometry<dim> &geometry, const double azimuth)
  {
    const auto [s, A] = hopper_parameters();
    double on_curve   = 0;
    double off_curve  = 0;
    for (unsigned int k = 0; k <= 40; ++k)
      {
        const double  theta = M_PI * k / 40;
        const Complex w     = boundary(theta);
        on_curve            = std::max(on_curve,
                            std::abs(geometry.signed_distance(
                              at<dim>(w.imag(), w.real(), azimuth))));
        const Complex n     = outward_normal(theta);
        // Within the smallest radius of curvature (0.2 um, at the neck).
        for (const double delta : {-1e-7, 1e-7})
          {
            const Complex moved = w + delta * n;
            off_curve           = std::max(off_curve,
                                 std::abs(geometry.signed_distance(
                                            at<dim>(std::abs(moved.imag()),
                                                    moved.real(),
                                                    azimuth)) -
                                          delta));
          }
      }
    check("  |d| on 41 boundary points < 1e-9 a0", on_curve < 1e-9 * a0);
    check("  d = +-0.1 um at 0.1 um along the normal, within 1e-9 a0",
          off_curve < 1e-9 * a0,
          std::to_string(off_curve / a0));
    const double tip = A / (1 - s);
    check("  d = 0 at the neck and the tips",
          std::abs(geometry.signed_distance(at<dim>(neck, 0, azimuth))) +
              std::abs(geometry.signed_distance(at<dim>(0, tip))) +
              std::abs(geometry.signed_distance(at<dim>(0, -tip))) <
            1e-9 * a0);
    check("  d < 0 inside the neck, > 0 outside",
          geometry.signed_distance(at<dim>(0.9 * neck, 0, azimuth)) < 0 &&
            geometry.signed_distance(at<dim>(1.1 * neck, 0, azimuth)) > 0);
    check("  height = length 2 A / (1 - nu^2)",
          std::abs(geometry.initial_height() / (2 * tip) - 1) < 1e-12);
  }

  /// pi int r^2 dz over the upper profile, Simpson on theta in [0, pi].
  double
  volume_of_revolution()
  {
    const unsigned int n   = 20000;
    const double       h   = M_PI / n;
    double             sum = 0;
    for (unsigned int k = 0; k <= n; ++k)
      {
        const double theta = k * h;
        const double dz =
          ((boundary(theta + 1e-7) - boundary(theta - 1e-7)) / 2e-7).real();
        const double weight = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
        sum += weight * std::pow(boundary(theta).imag(), 2) * dz;
      }
    return -M_PI * sum * h / 3;
  }

  void
  check_box_mesh()
  {
    deallog << "the planar doublet's box mesh" << std::endl;
    const SampleGeometry<2>                 geometry = doublet<2>("full");
    parallel::distributed::Triangulation<2> tria(MPI_COMM_WORLD);
    geometry.create_box_mesh(tria, false);
    const auto [s, A] = hopper_parameters();
    const double tip  = A / (1 - s);
    const auto   box  = GridTools::compute_bounding_box(tria);
    check("  the box reaches Box margin Radius beyond the tips",
          box.get_boundary_points().second[1] >= tip + 0.25 * a0 &&
            box.get_boundary_points().second[1] < tip + 0.5 * a0 &&
            box.get_boundary_points().first[1] ==
              -box.get_boundary_points().second[1]);
    check("  and Box width Radius sideways",
          std::abs(box.get_boundary_points().second[0] - 2 * a0) < 1e-12 * a0);
    check("  in coarse cells of Radius / 4",
          std::abs(tria.begin_active()->diameter() / std::sqrt(2.) -
                   0.25 * a0) < 1e-12 * a0);

    tria.refine_global(2);
    std::vector<Complex> polygon;
    double               chord_error = 0;
    for (unsigned int k = 0; k < 20000; ++k)
      {
        polygon.push_back(boundary(2 * M_PI * k / 20000));
        chord_error =
          std::max(chord_error,
                   std::abs(boundary(2 * M_PI * (k + 0.5) / 20000) -
                            0.5 * (boundary(2 * M_PI * k / 20000) +
                                   boundary(2 * M_PI * (k + 1) / 20000))));
      }
    deallog << "  the polygon's largest deviation from the curve < 1e-5 a0: "
            << (chord_error < 1e-5 * a0 ? "yes" : "no") << std::endl;
    double       largest_error = 0;
    unsigned int wrong_sign = 0, n_vertices = 0;
    for (const Point<2> &x : tria.get_vertices())
      {
        const Complex p(x[1], x[0]);
        double        distance = HUGE_VAL;
        bool          inside   = false;
        for (unsigned int k = 0; k < polygon.size(); ++k)
          {
            const Complex a = polygon[k], b = polygon[(k + 1) % polygon.size()];
            const double  t = std::clamp(
              std::real(std::conj(p - a) * (b - a)) / std::norm(b - a), 0., 1.);
            distance = std::min(distance, std::abs(p - a - t * (b - a)));
            if ((a.imag() > p.imag()) != (b.imag() > p.imag()) &&
                p.real() < a.real() + (p.imag() - a.imag()) /
                                        (b.imag() - a.imag()) *
                                        (b.real() - a.real()))
              inside = !inside;
          }
        const double d = geometry.signed_distance(x);
        largest_error =
          std::max(largest_error, std::abs(std::abs(d) - distance));
        if (distance > 1e-3 * a0 && (d < 0) != inside)
          ++wrong_sign;
        ++n_vertices;
      }
    deallog << "  " << n_vertices << " vertices" << std::endl;
    check("  |d| = the 20000-gon's distance at every vertex",
          largest_error < 2 * chord_error,
          std::to_string(largest_error / a0));
    check("  the sign of d is the 20000-gon's inside test at every vertex",
          wrong_sign == 0,
          std::to_string(wrong_sign));
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                    logfile("output");
  deallog.attach(logfile, /*print_job_id=*/false);
  deallog.depth_console(0);

  deallog << "planar" << std::endl;
  const SampleGeometry<2> planar = doublet<2>("full");
  check_distance(planar, 0);
  check("  area = pi R_f^2",
        std::abs(planar.sample_volume() / (M_PI * R_f * R_f) - 1) < 1e-12);

  deallog << "axisymmetric" << std::endl;
  const SampleGeometry<2> axisymmetric = doublet<2>("axisymmetric");
  check_distance(axisymmetric, 0);
  check(
    "  volume = pi int r^2 dz within 1e-9",
    std::abs(axisymmetric.sample_volume() / volume_of_revolution() - 1) < 1e-9,
    std::to_string(axisymmetric.sample_volume() / volume_of_revolution() - 1));

  deallog << "3D octant, turned by 0.3 about z" << std::endl;
  const SampleGeometry<3> octant = doublet<3>("octant");
  check_distance(octant, 0.3);
  check("  volume as axisymmetric",
        std::abs(octant.sample_volume() / axisymmetric.sample_volume() - 1) <
          1e-14);

  check_box_mesh();
}
