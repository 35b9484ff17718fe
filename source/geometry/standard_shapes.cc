// The sphere, the cylinder, the cube and the ellipsoid of revolution.

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/manifold_lib.h>

#include <spheroid/geometry/sample_shape.h>

#include <cmath>

namespace Spheroid
{
  namespace Geometry
  {
    using namespace dealii;

    namespace
    {
      constexpr types::manifold_id curved_surface_manifold = 0;
      constexpr types::manifold_id interior_manifold       = 1;

      bool
      is_reduced(const ShapeFrame &frame)
      {
        return frame.symmetry == Symmetry::octant;
      }

      /// A 3D sample, or axisymmetric the body of revolution of the section.
      template <int dim>
      bool
      is_solid_of_revolution_or_3d(const ShapeFrame &frame)
      {
        return dim == 3 || frame.symmetry == Symmetry::axisymmetric;
      }


      /// Distance to the box |x_d| <= Radius sideways, |z| <= Height / 2:
      /// the largest of the distances to the face planes (exact inside and
      /// near the faces).
      template <int dim>
      double
      box_distance(const ShapeFrame &frame, const Point<dim> &x)
      {
        double distance = std::abs(x[dim - 1]) - 0.5 * frame.height;
        for (unsigned int d = 0; d + 1 < dim; ++d)
          distance = std::max(distance, std::abs(x[d]) - frame.radius);
        return distance;
      }

      /// The computed part of a box (a cube, a 2D rectangle or square) in
      /// cells about cubic.
      template <int dim>
      void
      create_box_coarse_mesh(const ShapeFrame &frame, Triangulation<dim> &tria)
      {
        const double half_height = 0.5 * frame.height;
        Point<dim>   lower, upper;
        for (unsigned int d = 0; d < dim; ++d)
          {
            const double half = (d == dim - 1 ? half_height : frame.radius);
            lower[d]          = frame.has_symmetry_plane(d) ? 0 : -half;
            upper[d]          = half;
          }
        const double smallest = std::min(frame.radius, half_height);
        std::vector<unsigned int> repetitions(dim);
        for (unsigned int d = 0; d < dim; ++d)
          repetitions[d] =
            std::max(1, int(std::round((upper[d] - lower[d]) / smallest)));
        GridGenerator::subdivided_hyper_rectangle(tria,
                                                  repetitions,
                                                  lower,
                                                  upper);
      }

      /// Marks the free-surface faces whose vertices all lie at Radius from
      /// the origin (with @p about_axis, from the z axis) as the curved
      /// surface, and every cell as the interior, which follows the surface
      /// by transfinite interpolation.
      template <int dim>
      void
      mark_curved_surface(const ShapeFrame   &frame,
                          Triangulation<dim> &coarse,
                          const bool          about_axis)
      {
        coarse.set_all_manifold_ids(interior_manifold);
        const double tolerance = 1e-6 * frame.radius;
        for (const auto &cell : coarse.active_cell_iterators())
          for (const auto &face : cell->face_iterators())
            if (face->at_boundary() &&
                face->boundary_id() == BoundaryId::free_surface)
              {
                bool on_curve = true;
                for (const unsigned int v : face->vertex_indices())
                  {
                    Point<dim> p = face->vertex(v);
                    if (about_axis)
                      p[dim - 1] = 0;
                    on_curve &= std::abs(p.norm() - frame.radius) < tolerance;
                  }
                if (on_curve)
                  face->set_manifold_id(curved_surface_manifold);
              }
      }

      template <int dim>
      void
      attach_curved_surface(Triangulation<dim> &tria, const bool about_axis)
      {
        if (about_axis)
          {
            Tensor<1, dim> axis;
            axis[dim - 1] = 1;
            tria.set_manifold(curved_surface_manifold,
                              CylindricalManifold<dim>(axis, Point<dim>()));
          }
        else
          tria.set_manifold(curved_surface_manifold,
                            SphericalManifold<dim>(Point<dim>()));
        TransfiniteInterpolationManifold<dim> interior;
        interior.initialize(tria);
        tria.set_manifold(interior_manifold, interior);
      }
    } // namespace



    /// A sphere of Radius (2D: a disk).
    template <int dim>
    class Sphere : public SampleShape<dim>
    {
    public:
      Sphere(const ShapeFrame &frame, ParameterHandler &)
        : SampleShape<dim>(frame)
      {}

      double
      initial_height() const override
      {
        return 2 * this->frame.radius;
      }
      double
      volume() const override
      {
        const double R = this->frame.radius;
        return is_solid_of_revolution_or_3d<dim>(this->frame) ?
                 4. / 3 * M_PI * R * R * R :
                 M_PI * R * R;
      }
      double
      signed_distance(const Point<dim> &x) const override
      {
        return x.norm() - this->frame.radius;
      }
      bool
      has_sample_mesh() const override
      {
        return true;
      }
      void
      create_coarse_mesh(Triangulation<dim> &tria) const override
      {
        const double R = this->frame.radius;
        if (is_reduced(this->frame))
          GridGenerator::quarter_hyper_ball(tria, Point<dim>(), R);
        else if (this->frame.symmetry == Symmetry::axisymmetric)
          {
            if constexpr (dim == 2)
              {
                // The half disk r >= 0: the quadrant and its image under a
                // quarter turn, so that the cells are those of the
                // quadrant mesh (a turn keeps the cells' orientation).
                Triangulation<2> upper, lower;
                GridGenerator::quarter_hyper_ball(upper, Point<2>(), R);
                GridGenerator::quarter_hyper_ball(lower, Point<2>(), R);
                GridTools::rotate(-0.5 * M_PI, lower);
                GridGenerator::merge_triangulations(upper,
                                                    lower,
                                                    tria,
                                                    1e-8 * R);
              }
          }
        else
          GridGenerator::hyper_ball(tria, Point<dim>(), R);
      }
      void
      set_manifold_ids(Triangulation<dim> &coarse) const override
      {
        mark_curved_surface(this->frame, coarse, false);
      }
      void
      attach_manifolds(Triangulation<dim> &tria) const override
      {
        attach_curved_surface(tria, false);
      }
    };



    /// A shape whose height at rest is the entry Height.
    template <int dim>
    class ShapeOfGivenHeight : public SampleShape<dim>
    {
    public:
      explicit ShapeOfGivenHeight(const ShapeFrame &frame)
        : SampleShape<dim>(frame)
      {
        AssertThrow(frame.height > 0,
                    ExcMessage("Geometry/Height must be positive."));
      }

      double
      initial_height() const override
      {
        return this->frame.height;
      }
    };



    /// A cylinder of Radius and Height with its axis along z (2D: a
    /// rectangle 2 Radius wide).
    template <int dim>
    class Cylinder : public ShapeOfGivenHeight<dim>
    {
    public:
      Cylinder(const ShapeFrame &frame, ParameterHandler &)
        : ShapeOfGivenHeight<dim>(frame)
      {}
      double
      volume() const override
      {
        const double R = this->frame.radius, H = this->frame.height;
        return is_solid_of_revolution_or_3d<dim>(this->frame) ?
                 M_PI * R * R * H :
                 2 * R * H;
      }
      double
      signed_distance(const Point<dim> &x) const override
      {
        if constexpr (dim == 3)
          {
            Point<dim> radial = x;
            radial[dim - 1]   = 0;
            return std::max(radial.norm() - this->frame.radius,
                            std::abs(x[dim - 1]) - 0.5 * this->frame.height);
          }
        return box_distance(this->frame, x);
      }
      bool
      has_sample_mesh() const override
      {
        return true;
      }
      void
      create_coarse_mesh(Triangulation<dim> &tria) const override
      {
        if constexpr (dim == 3)
          {
            // Extrude a disk (or quarter disk) along z; layers of cells
            // about as thick as the disk's cells are wide.
            const double     R = this->frame.radius, H = this->frame.height;
            Triangulation<2> disk;
            if (is_reduced(this->frame))
              GridGenerator::quarter_hyper_ball(disk, Point<2>(), R);
            else
              GridGenerator::hyper_ball(disk, Point<2>(), R);
            const double extrusion = (is_reduced(this->frame) ? 0.5 * H : H);
            const unsigned int n_layers =
              std::max(1, int(std::round(extrusion / (0.5 * R))));
            GridGenerator::extrude_triangulation(disk,
                                                 n_layers + 1,
                                                 extrusion,
                                                 tria);
            if (!is_reduced(this->frame))
              GridTools::shift(Point<3>(0, 0, -0.5 * H), tria);
          }
        else
          create_box_coarse_mesh(this->frame, tria);
      }
      void
      set_manifold_ids(Triangulation<dim> &coarse) const override
      {
        mark_curved_surface(this->frame, coarse, dim == 3);
      }
      void
      attach_manifolds(Triangulation<dim> &tria) const override
      {
        attach_curved_surface(tria, dim == 3);
      }
    };



    /// A cube of edge 2 Radius sideways and Height along z (2D: a square
    /// or rectangle).
    template <int dim>
    class Cube : public ShapeOfGivenHeight<dim>
    {
    public:
      Cube(const ShapeFrame &frame, ParameterHandler &)
        : ShapeOfGivenHeight<dim>(frame)
      {
        AssertThrow(frame.symmetry != Symmetry::axisymmetric,
                    ExcMessage("Geometry/Symmetry = axisymmetric needs Shape "
                               "= sphere or cylinder (disk or rectangle); a "
                               "cube is not axisymmetric."));
      }

      double
      volume() const override
      {
        const double R = this->frame.radius, H = this->frame.height;
        return dim == 3 ? 4 * R * R * H : 2 * R * H;
      }
      double
      signed_distance(const Point<dim> &x) const override
      {
        return box_distance(this->frame, x);
      }
      bool
      has_sample_mesh() const override
      {
        return true;
      }
      void
      create_coarse_mesh(Triangulation<dim> &tria) const override
      {
        create_box_coarse_mesh(this->frame, tria);
      }
    };



    /// An ellipsoid of revolution about z with semi-axes Radius sideways
    /// and Height / 2 along z (2D: an ellipse); the fluid model only.
    template <int dim>
    class Ellipsoid : public ShapeOfGivenHeight<dim>
    {
    public:
      Ellipsoid(const ShapeFrame &frame, ParameterHandler &)
        : ShapeOfGivenHeight<dim>(frame)
      {}

      double
      volume() const override
      {
        const double R = this->frame.radius, c = 0.5 * this->frame.height;
        return is_solid_of_revolution_or_3d<dim>(this->frame) ?
                 4. / 3 * M_PI * R * R * c :
                 M_PI * R * c;
      }
      double
      signed_distance(const Point<dim> &x) const override
      {
        // (rho - 1) times the smaller semi-axis, rho^2 = (r/a)^2 + (z/c)^2:
        // the exact surface, and a gradient near it between 1 and the ratio
        // of the semi-axes.
        const double c      = 0.5 * this->frame.height;
        Point<dim>   scaled = x / this->frame.radius;
        scaled[dim - 1]     = x[dim - 1] / c;
        return (scaled.norm() - 1) * std::min(this->frame.radius, c);
      }
      bool
      has_sample_mesh() const override
      {
        return false;
      }
    };



    namespace
    {
      const ShapeRegistration<Sphere>   sphere({"sphere", "disk"}, "of Radius");
      const ShapeRegistration<Cylinder> cylinder({"cylinder", "rectangle"},
                                                 "of Radius and Height, its "
                                                 "axis along the compression "
                                                 "direction");
      const ShapeRegistration<Cube>     cube({"cube", "square"},
                                         "2 Radius wide and Height high");
      const ShapeRegistration<Ellipsoid> ellipsoid(
        {"ellipsoid", "ellipse"},
        "of revolution about z with semi-axes Radius sideways and Height / 2 "
        "along z (fluid model only: a drop relaxing under surface tension)");
    } // namespace
  }   // namespace Geometry
} // namespace Spheroid
