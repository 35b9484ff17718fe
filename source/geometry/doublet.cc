// Two equal spheres (2D: disks) joined by a neck: the starting shape of
// fusion, from Hopper's exact solution for the coalescence of two viscous
// cylinders.
//
// Hopper (J. Fluid Mech. 213 (1990) 349) shows that the planar Stokes flow
// driven by surface tension keeps two coalescing cylinders of radius a0 in
// one family of shapes: the images of the unit disk under the conformal map
//   w(zeta) = A zeta / (1 - nu^2 zeta^2),  A = R_f (1 - nu^4) / sqrt(1 + nu^4),
// with R_f = sqrt(2) a0 (the circle of the same area, which nu = 0 gives)
// and nu in (0, 1) falling from 1 (two touching circles) as the neck grows.
// Here the real axis of w is the z axis (the line of centres) and the
// imaginary one the radius r; the neck's half-width is
//   w(i) = R_f (1 - nu^2) / sqrt(1 + nu^4)
// and the length 2 w(1) = 2 A / (1 - nu^2).  In 3D and axisymmetric scenes
// the shape is the surface of revolution of the same profile about z.

#include <deal.II/base/exceptions.h>

#include <spheroid/geometry/sample_shape.h>

#include <cmath>
#include <complex>
#include <vector>

namespace Spheroid
{
  namespace Geometry
  {
    using namespace dealii;

    namespace
    {
      using Complex = std::complex<double>;

      /// The neck half-width of Hopper's shape nu for R_f.
      double
      neck_half_width(const double nu, const double R_f)
      {
        return R_f * (1 - nu * nu) / std::sqrt(1 + std::pow(nu, 4));
      }
    } // namespace



    template <int dim>
    class Doublet : public SampleShape<dim>
    {
    public:
      Doublet(const ShapeFrame &frame, ParameterHandler &prm)
        : SampleShape<dim>(frame)
        , equivalent_radius(std::sqrt(2.) * frame.radius)
      {
        const double neck = prm.get_double("Initial neck radius");
        AssertThrow(neck > 0 && neck < equivalent_radius,
                    ExcMessage("Geometry/Initial neck radius must lie "
                               "between 0 and sqrt(2) Radius (one circle "
                               "of the doublet's area)."));
        // The half-width falls monotonically from R_f at nu = 0 to 0 at
        // nu = 1: bisection.
        double low = 0, high = 1;
        for (unsigned int i = 0; i < 200 && high - low > 1e-16; ++i)
          {
            const double mid = 0.5 * (low + high);
            (neck_half_width(mid, equivalent_radius) > neck ? low : high) = mid;
          }
        nu = 0.5 * (low + high);
        A  = equivalent_radius * (1 - std::pow(nu, 4)) /
            std::sqrt(1 + std::pow(nu, 4));
        // Samples of the upper half of the profile (r >= 0), to start the
        // search for the nearest point.
        const unsigned int n_samples = 2048;
        for (unsigned int k = 0; k <= n_samples; ++k)
          samples.push_back(profile(M_PI * k / n_samples));
      }

      double
      initial_height() const override
      {
        return 2 * A / (1 - nu * nu);
      }

      double
      volume() const override
      {
        // Planar: the area pi R_f^2 of the whole family.  Of revolution:
        // pi int r^2 dz over the profile, dz = Re w'(theta) dtheta, by
        // Gauss-Legendre on panels of theta in [0, pi].
        if (dim == 2 && this->frame.symmetry != Symmetry::axisymmetric)
          return M_PI * equivalent_radius * equivalent_radius;
        const double gauss_points[3]  = {-std::sqrt(0.6), 0, std::sqrt(0.6)};
        const double gauss_weights[3] = {5. / 9, 8. / 9, 5. / 9};
        const unsigned int n_panels   = 4096;
        const double       panel      = M_PI / n_panels;
        double             sum        = 0;
        for (unsigned int p = 0; p < n_panels; ++p)
          for (unsigned int g = 0; g < 3; ++g)
            {
              const double theta =
                panel * (p + 0.5) + 0.5 * panel * gauss_points[g];
              const Complex w = profile(theta);
              sum += gauss_weights[g] * 0.5 * panel * w.imag() * w.imag() *
                     derivative(theta).real();
            }
        // theta runs from the tip at +z to the tip at -z: dz < 0.
        return -M_PI * sum;
      }

      double
      signed_distance(const Point<dim> &x) const override
      {
        // The point in the meridian half-plane (planar 2D: the plane, the
        // profile being symmetric about the axis).
        double r2 = 0;
        for (unsigned int d = 0; d + 1 < dim; ++d)
          r2 += x[d] * x[d];
        const Complex p(x[dim - 1], std::sqrt(r2));

        unsigned int nearest = 0;
        for (unsigned int k = 1; k < samples.size(); ++k)
          if (std::norm(p - samples[k]) < std::norm(p - samples[nearest]))
            nearest = k;
        // Golden-section search for the nearest point of the profile between
        // the neighbours of the nearest sample.
        const double step  = M_PI / (samples.size() - 1);
        double       a     = std::max(0., (nearest - 1.) * step);
        double       b     = std::min(M_PI, (nearest + 1.) * step);
        const double ratio = 0.5 * (std::sqrt(5.) - 1);
        double       c     = b - ratio * (b - a);
        double       d     = a + ratio * (b - a);
        for (unsigned int i = 0; i < 60; ++i)
          {
            if (std::norm(p - profile(c)) < std::norm(p - profile(d)))
              b = d;
            else
              a = c;
            c = b - ratio * (b - a);
            d = a + ratio * (b - a);
          }
        const double  theta    = 0.5 * (a + b);
        const Complex on_curve = profile(theta);
        // The profile runs counterclockwise: its outward normal is the
        // tangent turned by -90 degrees.
        const Complex tangent = derivative(theta);
        const Complex outward(tangent.imag(), -tangent.real());
        const double  side =
          (std::real(std::conj(p - on_curve) * outward) >= 0 ? 1. : -1.);
        return side * std::abs(p - on_curve);
      }

      bool
      has_sample_mesh() const override
      {
        return false;
      }

    private:
      /// The boundary point w(e^(i theta)).
      Complex
      profile(const double theta) const
      {
        const Complex zeta = std::polar(1., theta);
        return A * zeta / (1. - nu * nu * zeta * zeta);
      }

      /// dw/dtheta = i zeta w'(zeta), w'(zeta) = A (1 + nu^2 zeta^2) /
      /// (1 - nu^2 zeta^2)^2.
      Complex
      derivative(const double theta) const
      {
        const Complex zeta = std::polar(1., theta);
        const Complex q    = 1. - nu * nu * zeta * zeta;
        return Complex(0, 1) * zeta * A * (1. + nu * nu * zeta * zeta) /
               (q * q);
      }

      double               equivalent_radius;
      double               nu;
      double               A;
      std::vector<Complex> samples;
    };



    namespace
    {
      const ShapeRegistration<Doublet> doublet(
        {"doublet"},
        "two spheres (2D: disks) of Radius centred at z = -Radius and "
        "+Radius, joined by a neck of Initial neck radius (Hopper's exact "
        "shape of two coalescing cylinders; fluid model only)",
        [](ParameterHandler &prm) {
          prm.declare_entry("Initial neck radius",
                            "10e-6",
                            Patterns::Double(0),
                            "Shape = doublet: the radius of the neck that "
                            "joins the two spheres at z = 0 [m] (planar 2D: "
                            "its half-width); below sqrt(2) Radius.");
        });
    } // namespace
  }   // namespace Geometry
} // namespace Spheroid
