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
// the shape is the surface of revolution of the same profile about z.  The
// family itself is Geometry::HopperShape.

#include <deal.II/base/exceptions.h>

#include <spheroid/geometry/hopper_shape.h>
#include <spheroid/geometry/sample_shape.h>

#include <cmath>

namespace Spheroid
{
  namespace Geometry
  {
    using namespace dealii;

    template <int dim>
    class Doublet : public SampleShape<dim>
    {
    public:
      Doublet(const ShapeFrame &frame, ParameterHandler &prm)
        : SampleShape<dim>(frame)
        , shape(checked_shape(prm.get_double("Initial neck radius"),
                              std::sqrt(2.) * frame.radius))
      {}

      double
      initial_height() const override
      {
        return 2 * shape.half_length();
      }

      double
      volume() const override
      {
        // Planar: the area pi R_f^2 of the whole family.  Of revolution:
        // pi int r^2 dz over the profile, dz = Re w'(theta) dtheta, by
        // Gauss-Legendre on panels of theta in [0, pi].
        if (dim == 2 && this->frame.symmetry != Symmetry::axisymmetric)
          return M_PI * shape.equivalent_radius() * shape.equivalent_radius();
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
              const auto w = shape.boundary_point(theta);
              sum += gauss_weights[g] * 0.5 * panel * w.imag() * w.imag() *
                     shape.boundary_tangent(theta).real();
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
        return shape.signed_distance({x[dim - 1], std::sqrt(r2)});
      }

      bool
      has_sample_mesh() const override
      {
        return false;
      }

      bool
      between_plates() const override
      {
        return false;
      }

    private:
      static HopperShape
      checked_shape(const double neck, const double equivalent_radius)
      {
        AssertThrow(neck > 0 && neck < equivalent_radius,
                    ExcMessage("Geometry/Initial neck radius must lie "
                               "between 0 and sqrt(2) Radius (one circle "
                               "of the doublet's area)."));
        return HopperShape::with_neck_half_width(neck, equivalent_radius);
      }

      HopperShape shape;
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
