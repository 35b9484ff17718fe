#include <deal.II/base/exceptions.h>

#include <spheroid/geometry/hopper_shape.h>

#include <cmath>

namespace Spheroid
{
  namespace Geometry
  {
    using dealii::ExcMessage;

    namespace
    {
      double
      neck_half_width_of(const double nu, const double R_f)
      {
        return R_f * (1 - nu * nu) / std::sqrt(1 + std::pow(nu, 4));
      }
    } // namespace



    HopperShape::HopperShape(const double nu, const double equivalent_radius)
      : nu(nu)
      , R_f(equivalent_radius)
      , A(R_f * (1 - std::pow(nu, 4)) / std::sqrt(1 + std::pow(nu, 4)))
    {
      AssertThrow(nu > 0 && nu < 1 && R_f > 0,
                  ExcMessage("Hopper's shape needs 0 < nu < 1 and R_f > 0."));
      const unsigned int n_samples = 2048;
      for (unsigned int k = 0; k <= n_samples; ++k)
        samples.push_back(boundary_point(M_PI * k / n_samples));
    }



    HopperShape
    HopperShape::with_neck_half_width(const double neck,
                                      const double equivalent_radius)
    {
      AssertThrow(neck > 0 && neck < equivalent_radius,
                  ExcMessage("Hopper's shape needs a neck half-width "
                             "between 0 and R_f."));
      // The half-width falls monotonically from R_f at nu = 0 to 0 at
      // nu = 1: bisection.
      double low = 0, high = 1;
      for (unsigned int i = 0; i < 200 && high - low > 1e-16; ++i)
        {
          const double mid = 0.5 * (low + high);
          (neck_half_width_of(mid, equivalent_radius) > neck ? low : high) =
            mid;
        }
      return HopperShape(0.5 * (low + high), equivalent_radius);
    }



    double
    HopperShape::neck_half_width() const
    {
      return neck_half_width_of(nu, R_f);
    }



    double
    HopperShape::half_length() const
    {
      return A / (1 - nu * nu);
    }



    HopperShape::Complex
    HopperShape::boundary_point(const double theta) const
    {
      const Complex zeta = std::polar(1., theta);
      return A * zeta / (1. - nu * nu * zeta * zeta);
    }



    HopperShape::Complex
    HopperShape::boundary_tangent(const double theta) const
    {
      // i zeta w'(zeta), w'(zeta) = A (1 + nu^2 zeta^2) / (1 - nu^2 zeta^2)^2.
      const Complex zeta = std::polar(1., theta);
      const Complex q    = 1. - nu * nu * zeta * zeta;
      return Complex(0, 1) * zeta * A * (1. + nu * nu * zeta * zeta) / (q * q);
    }



    std::vector<HopperShape::Complex>
    HopperShape::boundary_points(const unsigned int n) const
    {
      std::vector<Complex> points(n);
      for (unsigned int k = 0; k < n; ++k)
        points[k] = boundary_point(2 * M_PI * k / n);
      return points;
    }



    double
    HopperShape::area(const unsigned int n) const
    {
      double sum = 0;
      for (unsigned int k = 0; k < n; ++k)
        {
          const double theta = 2 * M_PI * k / n;
          sum += std::imag(std::conj(boundary_point(theta)) *
                           boundary_tangent(theta));
        }
      return 0.5 * sum * 2 * M_PI / n;
    }



    double
    HopperShape::signed_distance(const Complex &point) const
    {
      // The shape is symmetric about the real axis: search its upper half.
      const Complex p(point.real(), std::abs(point.imag()));

      unsigned int nearest = 0;
      for (unsigned int k = 1; k < samples.size(); ++k)
        if (std::norm(p - samples[k]) < std::norm(p - samples[nearest]))
          nearest = k;
      // Golden-section search for the nearest point of the boundary between
      // the neighbours of the nearest sample.
      const double step  = M_PI / (samples.size() - 1);
      double       a     = std::max(0., (nearest - 1.) * step);
      double       b     = std::min(M_PI, (nearest + 1.) * step);
      const double ratio = 0.5 * (std::sqrt(5.) - 1);
      double       c     = b - ratio * (b - a);
      double       d     = a + ratio * (b - a);
      for (unsigned int i = 0; i < 60; ++i)
        {
          if (std::norm(p - boundary_point(c)) <
              std::norm(p - boundary_point(d)))
            b = d;
          else
            a = c;
          c = b - ratio * (b - a);
          d = a + ratio * (b - a);
        }
      const double  theta    = 0.5 * (a + b);
      const Complex on_curve = boundary_point(theta);
      // The boundary runs counterclockwise: its outward normal is the
      // tangent turned by -90 degrees.
      const Complex tangent = boundary_tangent(theta);
      const Complex outward(tangent.imag(), -tangent.real());
      const double  side =
        (std::real(std::conj(p - on_curve) * outward) >= 0 ? 1. : -1.);
      return side * std::abs(p - on_curve);
    }
  } // namespace Geometry
} // namespace Spheroid
