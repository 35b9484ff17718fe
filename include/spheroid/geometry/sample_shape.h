#ifndef spheroid_geometry_sample_shape_h
#define spheroid_geometry_sample_shape_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/grid/tria.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace Spheroid
{
  namespace Geometry
  {
    enum class Symmetry
    {
      full,
      octant, ///< 1/8 in 3D, 1/4 in 2D
      axisymmetric
    };

    /**
     * Boundary ids of the sample mesh: the free surface (where plates may
     * touch) and the symmetry planes x_d = 0, which get id 1 + d.
     */
    namespace BoundaryId
    {
      constexpr dealii::types::boundary_id free_surface = 0;
      constexpr dealii::types::boundary_id
      symmetry_plane(const unsigned int direction)
      {
        return 1 + direction;
      }
    } // namespace BoundaryId

    /// What a shape knows of the scene: the size entries of subsection
    /// Geometry and the part of the sample that is computed.
    struct ShapeFrame
    {
      double   radius;
      double   height;
      Symmetry symmetry;

      /// Whether the computed part ends at the plane x_d = 0 (octant: every
      /// direction; axisymmetric: the axis r = x_0 = 0).
      bool
      has_symmetry_plane(const unsigned int direction) const
      {
        return symmetry == Symmetry::octant ||
               (symmetry == Symmetry::axisymmetric && direction == 0);
      }
    };

    /**
     * The shape of the sample at rest, centred at the origin with its axis
     * along the last coordinate (z in 3D, y in 2D): its size, its signed
     * distance (the fluid's level set starts from it) and, for shapes the
     * solid model can take, the coarse mesh of the computed part with its
     * manifolds.  Each shape is a class of its own that registers itself
     * with ShapeRegistry under the names the entry Geometry/Shape takes.
     */
    template <int dim>
    class SampleShape
    {
    public:
      explicit SampleShape(const ShapeFrame &frame)
        : frame(frame)
      {}
      virtual ~SampleShape() = default;

      /// Extent along z at rest [m]: the plates start this far apart.
      virtual double
      initial_height() const = 0;

      /// Volume of the whole sample at rest: in 3D, and axisymmetric the
      /// body of revolution of the r-z section; in planar 2D the area of the
      /// section (per unit depth).
      virtual double
      volume() const = 0;

      /// Signed distance to the surface (or a function with the same zero
      /// set that is a distance near it), negative inside.
      virtual double
      signed_distance(const dealii::Point<dim> &x) const = 0;

      /// Whether create_coarse_mesh() can mesh the sample (the solid model
      /// needs it; the fluid meshes a box around any shape).
      virtual bool
      has_sample_mesh() const = 0;

      /// Whether the scene has the plates of subsection Loading; a shape
      /// without them (the fusion doublet) moves under its own forces
      /// alone, and its statistics add the neck and the length.
      virtual bool
      between_plates() const
      {
        return true;
      }

      /// The coarse mesh of the computed part of the sample.
      virtual void
      create_coarse_mesh(dealii::Triangulation<dim> &tria) const;

      /// Sets the manifold ids of the coarse mesh @p coarse (its boundary
      /// ids set) where its surface is curved; attach_manifolds() then
      /// attaches the manifolds of those ids to a copy of it.
      virtual void
      set_manifold_ids(dealii::Triangulation<dim> &coarse) const;
      virtual void
      attach_manifolds(dealii::Triangulation<dim> &tria) const;

    protected:
      ShapeFrame frame;
    };



    /**
     * The shapes by name.  Each shape's source registers its names (the
     * first is the 3D one, the others its 2D synonyms), a help text, its own
     * entries of subsection Geometry and a factory (ShapeRegistration), so
     * that a new shape is one new source file.
     */
    class ShapeRegistry
    {
    public:
      template <int dim>
      using Factory = std::function<std::unique_ptr<
        SampleShape<dim>>(const ShapeFrame &, dealii::ParameterHandler &)>;

      struct Entry
      {
        std::vector<std::string>                        names;
        std::string                                     help;
        std::function<void(dealii::ParameterHandler &)> declare_parameters;
        Factory<2>                                      create_2d;
        Factory<3>                                      create_3d;
      };

      static void
      add(Entry entry);

      /// The registered shapes, in alphabetical order of their first names.
      static const std::vector<Entry> &
      shapes();

      /// Declares the entry Shape and every shape's own entries in the
      /// current subsection of @p prm.
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /// The shape @p name (any of its names), reading its own entries
      /// from the current subsection of @p prm.
      template <int dim>
      static std::unique_ptr<SampleShape<dim>>
      create(const std::string        &name,
             const ShapeFrame         &frame,
             dealii::ParameterHandler &prm);
    };



    /// Registers the shape class @p Shape (a SampleShape<dim> for dim 2 and
    /// 3 with a constructor (frame, prm)) when the library is loaded.
    template <template <int> class Shape>
    struct ShapeRegistration
    {
      ShapeRegistration(
        const std::vector<std::string>                        &names,
        const std::string                                     &help,
        const std::function<void(dealii::ParameterHandler &)> &declare =
          [](dealii::ParameterHandler &) {})
      {
        ShapeRegistry::add(
          {names,
           help,
           declare,
           [](const ShapeFrame &frame, dealii::ParameterHandler &prm)
             -> std::unique_ptr<SampleShape<2>> {
             return std::make_unique<Shape<2>>(frame, prm);
           },
           [](const ShapeFrame &frame, dealii::ParameterHandler &prm)
             -> std::unique_ptr<SampleShape<3>> {
             return std::make_unique<Shape<3>>(frame, prm);
           }});
      }
    };
  } // namespace Geometry
} // namespace Spheroid

#endif
