#ifndef spheroid_verification_hopper_coalescence_h
#define spheroid_verification_hopper_coalescence_h

#include <spheroid/geometry/hopper_shape.h>

namespace Spheroid
{
  namespace Verification
  {
    /**
     * Hopper's exact solution for the coalescence of two equal viscous
     * cylinders of radius a0 (planar Stokes flow driven by surface tension
     * gamma, viscosity eta, no outer fluid; Hopper, J. Fluid Mech. 213
     * (1990) 349, and J. Am. Ceram. Soc. 76 (1993) 2947).  The shape stays
     * in the family Geometry::HopperShape with R_f = sqrt(2) a0, its
     * parameter nu falling from 1 (touching) at t = 0 as
     *
     *   t(nu) = (pi eta R_f / (2 gamma)) int_{nu^2}^1 dk / (k sqrt(1 + k^2)
     * K(k)),
     *
     * K the complete elliptic integral of the first kind of modulus k.  At
     * late times nu^2 ~ exp(-gamma t / (eta R_f)).  A run that starts from
     * the member nu0 is at the member parameter(time(nu0) + t) at its time
     * t.
     */
    class HopperCoalescence
    {
    public:
      HopperCoalescence(const double initial_radius,
                        const double viscosity,
                        const double surface_tension);

      /// R_f = sqrt(2) a0.
      double
      equivalent_radius() const
      {
        return R_f;
      }

      /// eta R_f / gamma [s], the late times' e-folding time of nu^2.
      double
      time_scale() const
      {
        return eta * R_f / gamma;
      }

      /// t(nu) [s] for nu in (0, 1].
      double
      time(const double nu) const;

      /// nu(t), the inverse of time(), for t >= 0.
      double
      parameter(const double t) const;

      /// The shape at time @p t > 0.
      Geometry::HopperShape
      shape(const double t) const;

      /// int_{k_low}^1 dk / (k sqrt(1 + k^2) K(k)) for k_low in (0, 1].
      static double
      time_integral(const double k_low);

      /// K(k) by the arithmetic-geometric mean pi / (2 AGM(1, k')), with
      /// the complementary modulus k' = sqrt(1 - k^2) given, so that K stays
      /// accurate as k -> 1.
      static double
      elliptic_k(const double complementary_modulus);

    private:
      double R_f;
      double eta;
      double gamma;
    };
  } // namespace Verification
} // namespace Spheroid

#endif
