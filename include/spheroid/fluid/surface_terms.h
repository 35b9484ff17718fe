#ifndef spheroid_fluid_surface_terms_h
#define spheroid_fluid_surface_terms_h

#include <deal.II/non_matching/fe_immersed_values.h>

#include <spheroid/contact/active_set.h>
#include <spheroid/contact/plate_contact.h>
#include <spheroid/fluid/flow_terms.h>

#include <vector>

namespace Spheroid
{
  namespace Fluid
  {
    /**
     * Surface tension gamma on the sample's surface Gamma (the zero level
     * set), in the Laplace-Beltrami form: the surface energy does the
     * virtual work -gamma int_Gamma P : grad w ds on a velocity w (P = I -
     * n n; axisymmetric, plus the hoop part w_r / r), which is the work of
     * gamma kappa n with no curvature to compute.  Taken at the surface's
     * position at the end of the step, x + dt v (semi-implicit), it adds
     * dt gamma int grad_Gamma v : grad_Gamma w ds to the matrix, which lifts
     * the explicit capillary step limit (dt below about eta h / gamma).
     */
    template <int dim>
    class SurfaceTension
    {
    public:
      explicit SurfaceTension(const double surface_tension);

      /// @p values reinitialised on the cell's surface quadrature.
      void
      add(const dealii::NonMatching::FEImmersedSurfaceValues<dim> &values,
          const Geometry::SampleGeometry<dim>                     &geometry,
          const FlowStep<dim>                                     &step,
          FlowCellSystem                                          &cell) const;

    private:
      const double gamma; ///< [N / m]
    };

    /// The plates' share on the sample's surface in one contact iterate.
    struct SurfaceContactTally
    {
      Contact::PlateForces forces;            ///< computed part [N]
      unsigned int         active_points = 0; ///< pushed by a plate
      unsigned int         free_points   = 0; ///< near a plate, free
    };

    /**
     * The plates' penalty law (Contact::held_contact_response, the solid's)
     * on the sample's surface: a surface point that will be through a
     * plate at the end of the step is pushed back in proportion to its
     * penetration; the active set frees the points the plates would pull.
     * The surface point x of t_n gets to y = x + dt v by the step's end,
     * where the plate is: the law is evaluated at y, anchored (sticking) at
     * x, and is linear in v through y.  On a surface, unlike a volume, the
     * penalty constrains no layer of the sample and does not lock.
     */
    template <int dim>
    class SurfaceContact
    {
    public:
      explicit SurfaceContact(const Contact::Friction friction);

      /// @p values reinitialised on the cell's surface quadrature;
      /// @p velocity the last iterate's velocity at its points.
      void
      add(const dealii::NonMatching::FEImmersedSurfaceValues<dim> &values,
          const std::vector<dealii::Tensor<1, dim>>               &velocity,
          const Geometry::SampleGeometry<dim>                     &geometry,
          const FlowStep<dim>                                     &step,
          Contact::ActiveSet<dim>                                 &active_set,
          SurfaceContactTally                                     &tally,
          FlowCellSystem                                          &cell) const;

    private:
      const Contact::Friction friction;
    };
  } // namespace Fluid
} // namespace Spheroid

#endif
