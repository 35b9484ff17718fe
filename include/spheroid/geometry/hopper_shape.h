#ifndef spheroid_geometry_hopper_shape_h
#define spheroid_geometry_hopper_shape_h

#include <complex>
#include <vector>

namespace Spheroid
{
  namespace Geometry
  {
    /**
     * One member of Hopper's family of shapes of two coalescing equal
     * cylinders (Hopper, J. Fluid Mech. 213 (1990) 349): the image of the
     * unit disk under the conformal map
     *
     *   w(zeta) = A zeta / (1 - nu^2 zeta^2),
     *   A = R_f (1 - nu^4) / sqrt(1 + nu^4),
     *
     * with R_f = sqrt(2) a0 for two cylinders of radius a0 (every member has
     * the area pi R_f^2) and nu in (0, 1): near 1 two touching circles, 0 one
     * circle of radius R_f.  Points are complex numbers z + i r, the real
     * axis the line of centres, the imaginary one across it; the shape is
     * symmetric about both.  The doublet's initial shape and the
     * verification of coalescence (Verification::HopperCoalescence) share
     * it.
     */
    class HopperShape
    {
    public:
      using Complex = std::complex<double>;

      /// The member @p nu in (0, 1) for R_f = @p equivalent_radius.
      HopperShape(const double nu, const double equivalent_radius);

      /// The member whose neck half-width is @p neck, in (0, R_f).
      static HopperShape
      with_neck_half_width(const double neck, const double equivalent_radius);

      double
      parameter() const
      {
        return nu;
      }

      double
      equivalent_radius() const
      {
        return R_f;
      }

      /// A of the map.
      double
      map_factor() const
      {
        return A;
      }

      /// w(i) = R_f (1 - nu^2) / sqrt(1 + nu^4): the half-width at z = 0.
      double
      neck_half_width() const;

      /// w(1) = A / (1 - nu^2): the largest z of the boundary.
      double
      half_length() const;

      /// The boundary point w(e^(i theta)); theta in [0, pi] runs over the
      /// upper half (r >= 0) from the tip at +z, counterclockwise.
      Complex
      boundary_point(const double theta) const;

      /// dw(e^(i theta))/dtheta.
      Complex
      boundary_tangent(const double theta) const;

      /// @p n boundary points at theta = 2 pi k / n, k = 0 .. n-1.
      std::vector<Complex>
      boundary_points(const unsigned int n) const;

      /// The area enclosed by the boundary, 1/2 int Im(conj(w) dw), by the
      /// trapezoidal rule in theta on @p n points (spectral for this
      /// periodic, analytic integrand).
      double
      area(const unsigned int n = 20000) const;

      /// Signed distance of @p p to the boundary, negative inside.
      double
      signed_distance(const Complex &p) const;

      bool
      contains(const Complex &p) const
      {
        return signed_distance(p) < 0;
      }

    private:
      double nu;
      double R_f;
      double A;
      /// Boundary points of the upper half, to start the search for the
      /// nearest point.
      std::vector<Complex> samples;
    };
  } // namespace Geometry
} // namespace Spheroid

#endif
