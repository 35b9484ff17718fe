#ifndef spheroid_geometry_sample_geometry_h
#define spheroid_geometry_sample_geometry_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/distributed/tria.h>

#include <spheroid/contact/plate_contact.h>
#include <spheroid/geometry/sample_shape.h>

#include <cmath>
#include <memory>
#include <string>

namespace Spheroid
{
  namespace Geometry
  {

    /**
     * The sample and where the plates are (subsection "Geometry"); the
     * sample's shape is a SampleShape chosen by the entry Shape.
     *
     * The sample is centred at the origin with its axis along the last
     * coordinate (z in 3D, y in 2D).  In that frame the two plates approach
     * symmetrically, each by half the plate approach d(t): for a quasi-static
     * test this is the same as a fixed lower plate and an upper plate moving
     * by d(t), and it keeps the sample centre at rest.
     */
    template <int dim>
    class SampleGeometry
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);

      /// Mesh of the sample (full, or the octant/quadrant x_d >= 0), with
      /// manifolds attached and refined as the parameters say; with
      /// @p refine = false only the coarse mesh (to load a saved one into).
      void
      create_sample_mesh(
        dealii::parallel::distributed::Triangulation<dim> &tria,
        const bool                                         refine = true) const;

      /// The fluid's fixed Eulerian box around the sample (the octant/quadrant
      /// x_d >= 0 with symmetry), reaching Box width Radius sideways from the
      /// axis and Box margin Radius beyond the plates' starting positions;
      /// coarse cells of Radius/4, then (with @p refine) Global refinement.
      /// Boundary ids: symmetry planes as on the sample mesh, open faces 0.
      void
      create_box_mesh(dealii::parallel::distributed::Triangulation<dim> &tria,
                      const bool refine = true) const;

      /// The sample's shape at rest.
      const SampleShape<dim> &
      shape() const
      {
        return *sample_shape;
      }

      /// The name the entry Shape gave.
      const std::string &
      shape_name() const
      {
        return name_of_shape;
      }

      /// Signed distance (or a function with the same zero set that is a
      /// distance near it) to the sample surface at rest, negative inside.
      double
      signed_distance(const dealii::Point<dim> &x) const
      {
        return sample_shape->signed_distance(x);
      }

      /// The plates for a given approach @p d of the upper plate; with octant
      /// symmetry only the upper plate (the lower one is the mirror image);
      /// none for a shape that is not between plates.
      Contact::PlatePair
      plates(const double approach, const bool present) const;

      /// Sample height at rest [m] (2 Radius for a sphere).
      double
      initial_height() const;

      /// Volume of the whole sample at rest (in planar 2D its area, per unit
      /// depth).
      double
      sample_volume() const;

      /// Factor from the computed part of the sample to the whole sample for
      /// volumes (8 for an octant in 3D, 4 for a quadrant in 2D).
      double
      volume_factor() const;

      /// Same for the force on the upper plate (4 in 3D, 2 in 2D).
      double
      force_factor() const;

      /// Height of the whole sample from the highest and the lowest
      /// coordinate of the computed part.
      double
      height_from_extent(const double lowest, const double highest) const;
      /// Width along x_0 of the whole sample from the extent of the computed
      /// part (which may end at the symmetry plane or the axis x_0 = 0).
      double
      width_from_extent(const double lowest, const double highest) const
      {
        return has_symmetry_plane(0) ? 2 * highest : highest - lowest;
      }

      /// True if only the half x_(dim-1) >= 0 is computed (octant symmetry),
      /// so the lower plate is the mirror image of the upper one.
      bool
      is_reduced() const
      {
        return symmetry == Symmetry::octant;
      }

      /// Whether the computed part ends at the plane x_d = 0 (octant: every
      /// direction; axisymmetric: the axis r = x_0 = 0).
      bool
      has_symmetry_plane(const unsigned int direction) const
      {
        return symmetry == Symmetry::octant ||
               (symmetry == Symmetry::axisymmetric && direction == 0);
      }

      /// Planar 2D scenes give forces per unit depth [N/m]; axisymmetric and
      /// 3D ones forces [N].
      bool
      force_is_per_unit_depth() const
      {
        return dim == 2 && !is_axisymmetric();
      }

      bool
      is_axisymmetric() const
      {
        return symmetry == Symmetry::axisymmetric;
      }

      /// Factor from the mesh's measure at reference point @p x to the
      /// sample's: 2 pi r for an axisymmetric scene (r = x_0), 1 otherwise.
      /// Every volume, surface and force integral carries it.
      double
      measure_weight(const dealii::Point<dim> &x) const
      {
        return is_axisymmetric() ? 2 * M_PI * x[0] : 1.;
      }

      Symmetry     symmetry                  = Symmetry::octant;
      double       radius                    = 110e-6;
      double       height                    = 220e-6;
      unsigned int global_refinement         = 2;
      unsigned int contact_refinement_levels = 0;
      double       contact_refinement_radius = 0.5;
      double       box_width                 = 2;
      double       box_margin                = 0.25;

    private:
      void
      set_boundary_ids(dealii::Triangulation<dim> &tria) const;

      std::string                             name_of_shape = "sphere";
      std::shared_ptr<const SampleShape<dim>> sample_shape;
    };
  } // namespace Geometry
} // namespace Spheroid

#endif
