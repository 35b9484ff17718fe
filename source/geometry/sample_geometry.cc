#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/manifold_lib.h>
#include <deal.II/grid/tria.h>

#include <spheroid/geometry/sample_geometry.h>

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
    } // namespace



    template <int dim>
    void
    SampleGeometry<dim>::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Geometry");
      prm.declare_entry("Shape",
                        "sphere",
                        Patterns::Selection(
                          "sphere|cylinder|cube|disk|rectangle|square|"
                          "ellipsoid|ellipse"),
                        "Shape of the sample: sphere, cylinder (axis along "
                        "the compression direction) or cube; in 2D the "
                        "cross-sections disk, rectangle, square (the 3D names "
                        "are accepted as synonyms). Fluid model only: "
                        "ellipsoid (ellipse in 2D), semi-axes Radius "
                        "sideways and Height / 2 along z (a drop relaxing "
                        "under surface tension).");
      prm.declare_entry("Radius",
                        "110e-6",
                        Patterns::Double(0),
                        "Sphere or cylinder radius, half edge of a cube [m].");
      prm.declare_entry("Height",
                        "220e-6",
                        Patterns::Double(0),
                        "Cylinder or cube height along the compression axis "
                        "[m]; a sphere's height is 2 Radius.");
      prm.declare_entry("Symmetry",
                        "octant",
                        Patterns::Selection("full|octant|axisymmetric"),
                        "full: the whole sample; octant: 1/8 in 3D (1/4 in "
                        "2D) with symmetry planes through the sample centre; "
                        "axisymmetric: the r-z half-plane (Dimension = 2).");
      prm.declare_entry("Global refinement",
                        "2",
                        Patterns::Integer(0, 10),
                        "Number of uniform refinements of the coarse mesh.");
      prm.declare_entry("Contact refinement levels",
                        "0",
                        Patterns::Integer(0, 10),
                        "Extra refinements of the cells near the points where "
                        "the plates first touch the sample.");
      prm.declare_entry("Contact refinement radius",
                        "0.5",
                        Patterns::Double(0),
                        "Size of the region refined near each first-contact "
                        "point, as a multiple of Radius.");
      prm.declare_entry("Box width",
                        "2",
                        Patterns::Double(1),
                        "Fluid model: the box reaches this multiple of Radius "
                        "sideways from the sample axis (the sample widens "
                        "to about 1.45 Radius at 49 % compression).");
      prm.declare_entry("Box margin",
                        "0.25",
                        Patterns::Double(0),
                        "Fluid model: the box reaches this multiple of Radius "
                        "beyond the plates' starting positions, so that the "
                        "plate regions are never empty.");
      prm.leave_subsection();
    }



    template <int dim>
    void
    SampleGeometry<dim>::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Geometry");
      const std::string s       = prm.get("Shape");
      shape                     = (s == "sphere" || s == "disk") ?
                                    Shape::sphere :
                                    ((s == "cylinder" || s == "rectangle") ?
                                       Shape::cylinder :
                                       ((s == "ellipsoid" || s == "ellipse") ? Shape::ellipsoid :
                                                                               Shape::cube));
      const std::string sym     = prm.get("Symmetry");
      symmetry                  = (sym == "full" ? Symmetry::full :
                                                   (sym == "octant" ? Symmetry::octant :
                                                                      Symmetry::axisymmetric));
      radius                    = prm.get_double("Radius");
      height                    = prm.get_double("Height");
      global_refinement         = prm.get_integer("Global refinement");
      contact_refinement_levels = prm.get_integer("Contact refinement levels");
      contact_refinement_radius = prm.get_double("Contact refinement radius");
      box_width                 = prm.get_double("Box width");
      box_margin                = prm.get_double("Box margin");
      prm.leave_subsection();

      AssertThrow(radius > 0, ExcMessage("Geometry/Radius must be positive."));
      AssertThrow(shape == Shape::sphere || height > 0,
                  ExcMessage("Geometry/Height must be positive."));
      AssertThrow(symmetry != Symmetry::axisymmetric || dim == 2,
                  ExcMessage("Geometry/Symmetry = axisymmetric describes "
                             "the r-z half-plane and needs Dimension = 2."));
      AssertThrow(symmetry != Symmetry::axisymmetric || shape != Shape::cube,
                  ExcMessage("Geometry/Symmetry = axisymmetric needs Shape = "
                             "sphere or cylinder (disk or rectangle); a cube "
                             "is not axisymmetric."));
    }



    template <int dim>
    double
    SampleGeometry<dim>::initial_height() const
    {
      return (shape == Shape::sphere ? 2 * radius : height);
    }



    template <int dim>
    double
    SampleGeometry<dim>::sample_volume() const
    {
      const double height_at_rest = initial_height();
      // A 3D sample or, axisymmetric, the body of revolution of the r-z
      // section (an axisymmetric cube is the cylinder of its section).
      const bool solid = dim == 3 || is_axisymmetric();
      switch (shape)
        {
          case Shape::sphere:
          case Shape::ellipsoid:
            return solid ?
                     4. / 3 * M_PI * radius * radius * 0.5 * height_at_rest :
                     M_PI * radius * 0.5 * height_at_rest;
          case Shape::cylinder:
            return solid ? M_PI * radius * radius * height_at_rest :
                           2 * radius * height_at_rest;
          case Shape::cube:
            return dim == 3 ? 4 * radius * radius * height_at_rest :
                   solid    ? M_PI * radius * radius * height_at_rest :
                              2 * radius * height_at_rest;
        }
      return 0;
    }



    template <int dim>
    double
    SampleGeometry<dim>::volume_factor() const
    {
      return is_reduced() ? std::pow(2., dim) : 1.;
    }



    template <int dim>
    double
    SampleGeometry<dim>::force_factor() const
    {
      return is_reduced() ? std::pow(2., dim - 1) : 1.;
    }



    template <int dim>
    double
    SampleGeometry<dim>::height_from_extent(const double lowest,
                                            const double highest) const
    {
      return is_reduced() ? 2 * highest : highest - lowest;
    }



    template <int dim>
    Contact::PlatePair
    SampleGeometry<dim>::plates(const double approach, const bool present) const
    {
      const double       half_gap = 0.5 * (initial_height() - approach);
      Contact::PlatePair pair;
      pair.present = present;
      pair.upper   = {half_gap, +1};
      if (present)
        {
          pair.plates.push_back(pair.upper);
          if (!is_reduced())
            pair.plates.push_back({-half_gap, -1});
        }
      return pair;
    }



    template <int dim>
    void
    SampleGeometry<dim>::create_coarse_mesh(Triangulation<dim> &tria) const
    {
      const double half_height = 0.5 * initial_height();
      if (shape == Shape::sphere)
        {
          if (is_reduced())
            GridGenerator::quarter_hyper_ball(tria, Point<dim>(), radius);
          else if (is_axisymmetric())
            {
              if constexpr (dim == 2)
                {
                  // The half disk r >= 0: the quadrant and its image under a
                  // quarter turn, so that the cells are those of the
                  // quadrant mesh (a turn keeps the cells' orientation).
                  Triangulation<2> upper, lower;
                  GridGenerator::quarter_hyper_ball(upper, Point<2>(), radius);
                  GridGenerator::quarter_hyper_ball(lower, Point<2>(), radius);
                  GridTools::rotate(-0.5 * M_PI, lower);
                  GridGenerator::merge_triangulations(upper,
                                                      lower,
                                                      tria,
                                                      1e-8 * radius);
                }
            }
          else
            GridGenerator::hyper_ball(tria, Point<dim>(), radius);
        }
      else if (shape == Shape::cylinder && dim == 3)
        {
          if constexpr (dim == 3)
            {
              // Extrude a disk (or quarter disk) along z; layers of cells
              // about as thick as the disk's cells are wide.
              Triangulation<2> disk;
              if (is_reduced())
                GridGenerator::quarter_hyper_ball(disk, Point<2>(), radius);
              else
                GridGenerator::hyper_ball(disk, Point<2>(), radius);
              const double extrusion = (is_reduced() ? half_height : height);
              const unsigned int n_layers =
                std::max(1, int(std::round(extrusion / (0.5 * radius))));
              GridGenerator::extrude_triangulation(disk,
                                                   n_layers + 1,
                                                   extrusion,
                                                   tria);
              if (!is_reduced())
                GridTools::shift(Point<3>(0, 0, -half_height), tria);
            }
        }
      else
        {
          // Box: a cube or a 2D rectangle/square, cells about cubic.
          Point<dim> lower, upper;
          for (unsigned int d = 0; d < dim; ++d)
            {
              const double half = (d == dim - 1 ? half_height : radius);
              lower[d]          = has_symmetry_plane(d) ? 0 : -half;
              upper[d]          = half;
            }
          const double              smallest = std::min(radius, half_height);
          std::vector<unsigned int> repetitions(dim);
          for (unsigned int d = 0; d < dim; ++d)
            repetitions[d] =
              std::max(1, int(std::round((upper[d] - lower[d]) / smallest)));
          GridGenerator::subdivided_hyper_rectangle(tria,
                                                    repetitions,
                                                    lower,
                                                    upper);
        }
    }



    template <int dim>
    void
    SampleGeometry<dim>::set_boundary_ids(Triangulation<dim> &tria) const
    {
      const double tolerance = 1e-8 * radius;
      for (const auto &cell : tria.active_cell_iterators())
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary())
            {
              face->set_boundary_id(BoundaryId::free_surface);
              for (unsigned int d = 0; d < dim; ++d)
                if (has_symmetry_plane(d))
                  if (std::abs(face->center()[d]) < tolerance)
                    face->set_boundary_id(BoundaryId::symmetry_plane(d));
            }
    }



    template <int dim>
    void
    SampleGeometry<dim>::create_sample_mesh(
      parallel::distributed::Triangulation<dim> &tria,
      const bool                                 refine) const
    {
      Triangulation<dim> coarse;
      create_coarse_mesh(coarse);
      set_boundary_ids(coarse);

      // Curved parts: the sphere's surface, or the cylinder's mantle; the
      // interior follows by transfinite interpolation.
      const bool curved = (shape != Shape::cube);
      if (curved)
        {
          coarse.set_all_manifold_ids(interior_manifold);
          const double tolerance = 1e-6 * radius;
          for (const auto &cell : coarse.active_cell_iterators())
            for (const auto &face : cell->face_iterators())
              if (face->at_boundary() &&
                  face->boundary_id() == BoundaryId::free_surface)
                {
                  bool on_curve = true;
                  for (const unsigned int v : face->vertex_indices())
                    {
                      Point<dim> p = face->vertex(v);
                      if (shape == Shape::cylinder && dim == 3)
                        p[dim - 1] = 0;
                      on_curve &= std::abs(p.norm() - radius) < tolerance;
                    }
                  if (on_curve)
                    face->set_manifold_id(curved_surface_manifold);
                }
        }
      coarse.reset_all_manifolds();
      tria.copy_triangulation(coarse);

      if (curved)
        {
          if (shape == Shape::cylinder && dim == 3)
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

      if (!refine)
        return;
      tria.refine_global(global_refinement);

      // Refine the region around the points where the plates first touch
      // the sample, where the contact zone grows from.
      std::vector<Point<dim>> first_contacts(1);
      first_contacts[0][dim - 1] = 0.5 * initial_height();
      if (!is_reduced())
        first_contacts.push_back(-first_contacts[0]);
      for (unsigned int level = 0; level < contact_refinement_levels; ++level)
        {
          for (const auto &cell : tria.active_cell_iterators())
            if (cell->is_locally_owned())
              for (const Point<dim> &p : first_contacts)
                if (cell->center().distance(p) <
                    contact_refinement_radius * radius + 0.5 * cell->diameter())
                  cell->set_refine_flag();
          tria.execute_coarsening_and_refinement();
        }
    }



    template <int dim>
    void
    SampleGeometry<dim>::create_box_mesh(
      parallel::distributed::Triangulation<dim> &tria,
      const bool                                 refine) const
    {
      const double              cell = 0.25 * radius;
      Point<dim>                lower, upper;
      std::vector<unsigned int> repetitions(dim);
      for (unsigned int d = 0; d < dim; ++d)
        {
          const double half =
            (d == dim - 1 ? 0.5 * initial_height() + box_margin * radius :
                            box_width * radius);
          // Whole coarse cells: round the extent up to a multiple of them.
          const unsigned int n = std::ceil(half / cell - 1e-9);
          upper[d]             = n * cell;
          lower[d]             = has_symmetry_plane(d) ? 0 : -upper[d];
          repetitions[d]       = has_symmetry_plane(d) ? n : 2 * n;
        }
      Triangulation<dim> coarse;
      GridGenerator::subdivided_hyper_rectangle(coarse,
                                                repetitions,
                                                lower,
                                                upper);
      set_boundary_ids(coarse);
      tria.copy_triangulation(coarse);
      if (refine)
        tria.refine_global(global_refinement);
    }



    template <int dim>
    double
    SampleGeometry<dim>::signed_distance(const Point<dim> &x) const
    {
      if (shape == Shape::sphere)
        return x.norm() - radius;
      if (shape == Shape::ellipsoid)
        {
          // (rho - 1) times the smaller semi-axis, rho^2 = (r/a)^2 + (z/c)^2:
          // the exact surface, and a gradient near it between 1 and the
          // ratio of the semi-axes.
          Point<dim> scaled = x / radius;
          scaled[dim - 1]   = x[dim - 1] / (0.5 * height);
          return (scaled.norm() - 1) * std::min(radius, 0.5 * height);
        }
      // Cylinder (3D): radial and axial distances; box: the largest of the
      // distances to the face planes.  Exact inside and near the faces.
      const double axial = std::abs(x[dim - 1]) - 0.5 * height;
      if (shape == Shape::cylinder && dim == 3)
        {
          Point<dim> radial = x;
          radial[dim - 1]   = 0;
          return std::max(radial.norm() - radius, axial);
        }
      double distance = axial;
      for (unsigned int d = 0; d + 1 < dim; ++d)
        distance = std::max(distance, std::abs(x[d]) - radius);
      return distance;
    }



    template class SampleGeometry<2>;
    template class SampleGeometry<3>;
  } // namespace Geometry
} // namespace Spheroid
