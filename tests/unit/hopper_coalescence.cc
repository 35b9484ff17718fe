// Checks Verification::HopperCoalescence and Geometry::HopperShape, Hopper's
// exact coalescence of two equal viscous cylinders (a0 = 100 um,
// eta = 1e5 Pa s, gamma = 5 mN/m, so eta R_f / gamma = 2828 s):
//  - t(nu) = (pi eta R_f / (2 gamma)) int_{nu^2}^1 dk / (k sqrt(1 + k^2) K(k))
//    against the integral computed independently in Python (mpmath.quad at
//    40 digits with mpmath.ellipk(k^2), in x = ln k; scipy.integrate.quad
//    with scipy.special.ellipk(k^2) in k agrees to 1e-14), to 1e-12 at
//    eight nu from 0.999 to 0.01;
//  - K(k) by the arithmetic-geometric mean against std::comp_ellint_1;
//  - nu(t(nu)) = nu to 1e-13, from nu = 1 - 1e-7 to 1e-4;
//  - the late-time limit: ln nu^2 + gamma t / (eta R_f) tends to
//    C0 = -0.32179621162988852 (the same Python integral of
//    1/(sqrt(1 + k^2) K(k)) - 2/pi over x = ln k), with a gap falling as
//    nu^4, i.e. by e^-4 from t = 4 to t = 6 eta R_f / gamma;
//  - the shape: the area 2 pi a0^2 for every nu (trapezoidal rule on the
//    boundary), the neck half-width R_f (1 - nu^2)/sqrt(1 + nu^4) at w(i),
//    the half-length A / (1 - nu^2) as the largest z of the boundary, the
//    limits nu -> 1 (touching circles: half-length 2 a0, no neck) and
//    nu -> 0 (the circle R_f); the signed distance zero on the boundary,
//    +-delta at delta along the normal, and the inside test.

#include <deal.II/base/logstream.h>

#include <spheroid/geometry/hopper_shape.h>
#include <spheroid/verification/hopper_coalescence.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <fstream>
#include <string>

#include "check_tools.h"

using namespace dealii;
using Spheroid::Geometry::HopperShape;
using Spheroid::Verification::HopperCoalescence;
using UnitTest::check;
using UnitTest::rounded;
using Complex = std::complex<double>;

namespace
{
  const double a0 = 100e-6, eta = 1e5, gamma_s = 5e-3;
  const double R_f = std::sqrt(2.) * a0;

  void
  check_time()
  {
    deallog << "t(nu)" << std::endl;
    const HopperCoalescence hopper(a0, eta, gamma_s);
    check("  eta R_f / gamma = 2828.43 s",
          std::abs(hopper.time_scale() - eta * R_f / gamma_s),
          1e-12);
    // nu, int_{nu^2}^1 dk / (k sqrt(1 + k^2) K(k)) (mpmath, 40 digits).
    const double reference[][2] = {{0.999, 3.0750939383255822685e-4},
                                   {0.99, 4.1376181899022105682e-3},
                                   {0.9, 6.6407779311331332036e-2},
                                   {0.7, 3.0325248816904790302e-1},
                                   {0.5, 6.9234932656988339583e-1},
                                   {0.3, 1.3300133045514704446},
                                   {0.1, 2.7269044370912136895},
                                   {0.01, 5.6586229624261764081}};
    double       worst          = 0;
    for (const auto &[nu, integral] : reference)
      {
        const double exact = 0.5 * M_PI * hopper.time_scale() * integral;
        worst = std::max(worst, std::abs(hopper.time(nu) - exact) / exact);
      }
    check("  t(nu) against the independent integral at 8 nu", worst, 1e-12);
    check("  t(1) = 0", hopper.time(1) == 0);

    double k_error = 0;
    for (const double k : {0., 0.1, 0.5, 0.9, 0.99, 0.999999})
      k_error =
        std::max(k_error,
                 std::abs(HopperCoalescence::elliptic_k(std::sqrt(1 - k * k)) /
                            std::comp_ellint_1(k) -
                          1));
    check("  K by the AGM against std::comp_ellint_1", k_error, 1e-14);
  }



  void
  check_inverse()
  {
    deallog << "nu(t)" << std::endl;
    const HopperCoalescence hopper(a0, eta, gamma_s);
    double                  worst = 0;
    for (const double nu : {1 - 1e-7, 0.999, 0.9, 0.5, 0.1, 0.01, 1e-4})
      worst =
        std::max(worst, std::abs(hopper.parameter(hopper.time(nu)) - nu) / nu);
    check("  nu(t(nu)) = nu at 7 nu", worst, 1e-13);
    check("  nu(0) = 1", hopper.parameter(0) == 1);
    check("  shape(t(0.5)) has nu = 0.5",
          std::abs(hopper.shape(hopper.time(0.5)).parameter() - 0.5),
          1e-13);
  }



  void
  check_late_times()
  {
    deallog << "late times" << std::endl;
    const HopperCoalescence hopper(a0, eta, gamma_s);
    const double            tau = hopper.time_scale();
    const double            C0  = -0.32179621162988852;
    auto                    gap = [&](const double t) {
      const double nu = hopper.parameter(t);
      return std::log(nu * nu) + t / tau - C0;
    };
    check("  ln nu^2 + t gamma / (eta R_f) = C0 at t = 20 eta R_f / gamma",
          std::abs(gap(20 * tau)),
          1e-12);
    const double ratio = gap(6 * tau) / gap(4 * tau);
    check("  the gap falls by " + rounded(ratio) +
            " from t = 4 to 6 eta R_f / gamma, e^-4 = 0.0183 (as nu^4)",
          std::abs(ratio / std::exp(-4.) - 1),
          0.05);
  }



  void
  check_shape()
  {
    deallog << "the shape" << std::endl;
    double area_error = 0, neck_error = 0, length_error = 0;
    for (const double nu : {0.99, 0.9, 0.7, 0.5, 0.3, 0.1, 0.01})
      {
        const HopperShape shape(nu, R_f);
        area_error =
          std::max(area_error,
                   std::abs(shape.area() / (2 * M_PI * a0 * a0) - 1));
        const double neck =
          R_f * (1 - nu * nu) / std::sqrt(1 + std::pow(nu, 4));
        neck_error =
          std::max({neck_error,
                    std::abs(shape.neck_half_width() - neck) / a0,
                    std::abs(shape.boundary_point(M_PI / 2).imag() - neck) / a0,
                    std::abs(shape.boundary_point(M_PI / 2).real()) / a0});
        double longest = 0;
        for (const Complex &w : shape.boundary_points(20000))
          longest = std::max(longest, w.real());
        const double A =
          R_f * (1 - std::pow(nu, 4)) / std::sqrt(1 + std::pow(nu, 4));
        length_error =
          std::max({length_error,
                    std::abs(shape.half_length() - A / (1 - nu * nu)) / a0,
                    std::abs(longest - shape.half_length()) / a0});
      }
    check("  area = 2 pi a0^2 at 7 nu from 0.99 to 0.01", area_error, 1e-13);
    check("  neck half-width at w(i)", neck_error, 1e-14);
    check("  half-length A/(1 - nu^2) = largest z of the boundary",
          length_error,
          1e-14);

    const HopperShape touching(1 - 1e-6, R_f);
    check("  nu = 1 - 1e-6: half-length 2 a0",
          std::abs(touching.half_length() / (2 * a0) - 1),
          1e-6);
    check("  nu = 1 - 1e-6: neck below 3e-6 a0",
          touching.neck_half_width() / a0,
          3e-6);
    const HopperShape round(1e-4, R_f);
    const double      radius_spread = std::abs(round.half_length() - R_f) +
                                 std::abs(round.neck_half_width() - R_f);
    check("  nu = 1e-4: the circle R_f", radius_spread / R_f, 1e-7);

    const HopperShape shape = HopperShape::with_neck_half_width(20e-6, R_f);
    check("  with_neck_half_width(20 um)",
          std::abs(shape.neck_half_width() - 20e-6) / a0,
          1e-14);
    double       on_boundary = 0, along_normal = 0;
    const double delta = 0.1e-6;
    for (unsigned int k = 0; k < 41; ++k)
      {
        const double  theta = 2 * M_PI * (k + 0.3) / 41;
        const Complex w     = shape.boundary_point(theta);
        const Complex t     = shape.boundary_tangent(theta);
        const Complex n     = Complex(t.imag(), -t.real()) / std::abs(t);
        on_boundary = std::max(on_boundary, std::abs(shape.signed_distance(w)));
        along_normal =
          std::max({along_normal,
                    std::abs(shape.signed_distance(w + delta * n) - delta),
                    std::abs(shape.signed_distance(w - delta * n) + delta)});
      }
    check("  |d| on 41 boundary points, over a0", on_boundary / a0, 1e-9);
    check("  d = +-0.1 um at 0.1 um along the normal, over a0",
          along_normal / a0,
          1e-9);
    check("  the centres and the neck's middle are inside, the point beyond "
          "the neck and a far point outside",
          shape.contains({a0, 0}) && shape.contains({-a0, 0}) &&
            shape.contains({0, 0}) && !shape.contains({0, 1.01 * 20e-6}) &&
            !shape.contains({0, -1.01 * 20e-6}) &&
            !shape.contains({3 * a0, 0}));
  }
} // namespace



int
main()
{
  std::ofstream logfile("output");
  deallog.attach(logfile, /*print_job_id=*/false);
  deallog.depth_console(0);

  check_time();
  check_inverse();
  check_late_times();
  check_shape();
}
