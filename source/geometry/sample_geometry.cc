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

    template <int dim>
    void
    SampleGeometry<dim>::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Geometry");
      ShapeRegistry::declare_parameters(prm);
      prm.declare_entry(
        "Radius",
        "110e-6",
        Patterns::Double(0),
        "Radius of the sphere, the cylinder or each sphere of a doublet; half the width of a cube [m].");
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
      name_of_shape             = prm.get("Shape");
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

      AssertThrow(radius > 0, ExcMessage("Geometry/Radius must be positive."));
      AssertThrow(symmetry != Symmetry::axisymmetric || dim == 2,
                  ExcMessage("Geometry/Symmetry = axisymmetric describes "
                             "the r-z half-plane and needs Dimension = 2."));
      sample_shape =
        ShapeRegistry::create<dim>(name_of_shape,
                                   ShapeFrame{radius, height, symmetry},
                                   prm);
      prm.leave_subsection();
    }



    template <int dim>
    double
    SampleGeometry<dim>::initial_height() const
    {
      return sample_shape->initial_height();
    }



    template <int dim>
    double
    SampleGeometry<dim>::sample_volume() const
    {
      return sample_shape->volume();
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
      pair.present = present && sample_shape->between_plates();
      pair.upper   = {half_gap, +1};
      if (pair.present)
        {
          pair.plates.push_back(pair.upper);
          if (!is_reduced())
            pair.plates.push_back({-half_gap, -1});
        }
      return pair;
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
      sample_shape->create_coarse_mesh(coarse);
      set_boundary_ids(coarse);
      sample_shape->set_manifold_ids(coarse);
      coarse.reset_all_manifolds();
      tria.copy_triangulation(coarse);
      sample_shape->attach_manifolds(tria);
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



    template class SampleGeometry<2>;
    template class SampleGeometry<3>;
  } // namespace Geometry
} // namespace Spheroid
