#include <deal.II/base/exceptions.h>

#include <spheroid/verification/hopper_coalescence.h>

#include <cmath>

namespace Spheroid
{
  namespace Verification
  {
    using dealii::ExcMessage;

    namespace
    {
      /// 1 / (sqrt(1 + k^2) K(k)) at k = e^x, x <= 0: the integrand of
      /// t(nu) in x = ln k, smooth as k -> 0 (where it tends to 2/pi) and
      /// falling to 0 like 1/ln(1/|x|) as k -> 1.
      double
      integrand(const double x)
      {
        const double k                     = std::exp(x);
        const double complementary_modulus = std::sqrt(-std::expm1(2 * x));
        return 1 / (std::sqrt(1 + k * k) *
                    HopperCoalescence::elliptic_k(complementary_modulus));
      }
    } // namespace



    HopperCoalescence::HopperCoalescence(const double initial_radius,
                                         const double viscosity,
                                         const double surface_tension)
      : R_f(std::sqrt(2.) * initial_radius)
      , eta(viscosity)
      , gamma(surface_tension)
    {
      AssertThrow(initial_radius > 0 && viscosity > 0 && surface_tension > 0,
                  ExcMessage("Hopper's coalescence needs a positive radius, "
                             "viscosity and surface tension."));
    }



    double
    HopperCoalescence::elliptic_k(const double complementary_modulus)
    {
      double a = 1, b = complementary_modulus;
      for (unsigned int i = 0; i < 64 && std::abs(a - b) > 1e-16 * a; ++i)
        {
          const double mean = 0.5 * (a + b);
          b                 = std::sqrt(a * b);
          a                 = mean;
        }
      return M_PI / (2 * a);
    }



    double
    HopperCoalescence::time_integral(const double k_low)
    {
      AssertThrow(k_low > 0 && k_low <= 1,
                  ExcMessage("Hopper's time integral needs 0 < k <= 1."));
      if (k_low == 1)
        return 0;
      // Tanh-sinh quadrature in x = ln k over [ln k_low, 0]: it takes the
      // logarithmic end at k = 1 in its stride.  Abscissae are placed by
      // their distance to the nearer end, so that none rounds onto k = 1.
      const double a = std::log(k_low), half = -0.5 * a;
      const double largest_t = 4; // weights beyond are below 1e-37
      auto         pair_sum  = [&](const double t) {
        const double u        = 0.5 * M_PI * std::sinh(t);
        const double distance = 2 * half / (1 + std::exp(2 * u));
        const double weight =
          half * 0.5 * M_PI * std::cosh(t) / std::pow(std::cosh(u), 2);
        return weight * (integrand(-distance) + integrand(a + distance));
      };
      double h   = 1;
      double sum = half * 0.5 * M_PI * integrand(a + half);
      for (double t = h; t <= largest_t; t += h)
        sum += pair_sum(t);
      double estimate = h * sum;
      for (unsigned int level = 1; level <= 12; ++level)
        {
          h /= 2;
          for (double t = h; t <= largest_t; t += 2 * h)
            sum += pair_sum(t);
          const double previous = estimate;
          estimate              = h * sum;
          // The error of a level is about the square of the previous
          // level's change: stop once that change is at round-off.
          if (level >= 3 && std::abs(estimate - previous) <= 1e-15 * estimate)
            break;
        }
      return estimate;
    }



    double
    HopperCoalescence::time(const double nu) const
    {
      AssertThrow(nu > 0 && nu <= 1,
                  ExcMessage("Hopper's t(nu) needs 0 < nu <= 1."));
      return 0.5 * M_PI * time_scale() * time_integral(nu * nu);
    }



    double
    HopperCoalescence::parameter(const double t) const
    {
      AssertThrow(t >= 0, ExcMessage("Hopper's nu(t) needs t >= 0."));
      if (t == 0)
        return 1;
      // Safeguarded Newton in s = ln nu^2, in which t is nearly linear at
      // late times: dt/ds = -(pi/2) time_scale / (sqrt(1 + k^2) K(k)),
      // k = e^s.  t falls as s grows, t(0) = 0.
      const double c        = 0.5 * M_PI * time_scale();
      auto         residual = [&](const double s) {
        return c * time_integral(std::exp(s)) - t;
      };
      double low = -1, high = 0;
      while (residual(low) < 0)
        {
          high = low;
          low *= 2;
        }
      double s = 0.5 * (low + high);
      for (unsigned int i = 0; i < 200; ++i)
        {
          const double f       = residual(s);
          (f > 0 ? low : high) = s;
          const double slope   = -c * integrand(s);
          double       next    = s - f / slope;
          if (!(next > low && next < high))
            next = 0.5 * (low + high);
          const bool converged =
            std::abs(next - s) <= 1e-15 * std::max(1., std::abs(s));
          s = next;
          if (converged || high - low <= 1e-15 * std::max(1., std::abs(s)))
            break;
        }
      return std::exp(0.5 * s);
    }



    Geometry::HopperShape
    HopperCoalescence::shape(const double t) const
    {
      return Geometry::HopperShape(parameter(t), R_f);
    }
  } // namespace Verification
} // namespace Spheroid
