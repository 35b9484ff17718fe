#ifndef spheroid_contact_plate_contact_h
#define spheroid_contact_plate_contact_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <mpi.h>

#include <vector>

namespace Spheroid
{
  namespace Contact
  {
    enum class Friction
    {
      frictionless,
      sticking
    };

    /**
     * A rigid plate: the plane x[dim-1] = position.  An upper plate keeps the
     * sample below it (side = +1), a lower plate above it (side = -1).
     */
    struct RigidPlate
    {
      double position;
      int    side;

      /// How far a point @p x has gone through the plate [m]; positive means
      /// penetration, negative an open gap.
      template <int dim>
      double
      penetration(const dealii::Point<dim> &x) const
      {
        return side * (x[dim - 1] - position);
      }
    };

    /// The plates that touch the sample at one time.
    struct PlatePair
    {
      std::vector<RigidPlate> plates; ///< empty once the plates vanished
      RigidPlate              upper;  ///< the plate whose force is reported
      bool                    present;
    };

    /// Penalty traction at one surface point, with its derivative with
    /// respect to the point's current position.
    template <int dim>
    struct ContactResponse
    {
      dealii::Tensor<1, dim> traction;  ///< force per reference area on the
                                        ///< sample [Pa]
      dealii::Tensor<2, dim> stiffness; ///< d traction / d x [Pa/m]
      double                 penetration;
      bool                   in_contact;
    };

    /**
     * The unilateral penalty law of a rigid plate: a plate pushes with
     * normal_penalty * penetration when the point is through it and never
     * pulls.  With sticking friction a point in contact is also pulled back
     * tangentially towards @p anchor, where it first touched the plate,
     * with the same penalty.
     */
    template <int dim>
    ContactResponse<dim>
    plate_contact_response(const RigidPlate         &plate,
                           const dealii::Point<dim> &x,
                           const dealii::Point<dim> &anchor,
                           const double              normal_penalty,
                           const Friction            friction);

    /**
     * The same law for a point that an active-set iteration holds in
     * contact: the push normal_penalty * penetration (and, sticking, the
     * tangential pull) whatever the sign of the penetration, linear in
     * @p x.  The iteration frees the point if the plate pulls it.
     */
    template <int dim>
    ContactResponse<dim>
    held_contact_response(const RigidPlate         &plate,
                          const dealii::Point<dim> &x,
                          const dealii::Point<dim> &anchor,
                          const double              normal_penalty,
                          const Friction            friction);

    /// The force that @p response puts on its plate, per unit of the
    /// measure of the point (positive: the plate is pushed away) [N/m^2].
    template <int dim>
    double
    plate_load(const RigidPlate &plate, const ContactResponse<dim> &response)
    {
      return -plate.side * response.traction[dim - 1];
    }

    /**
     * The forces on the two plates of a PlatePair, summed over the points of
     * the computed part of the sample [N], and how the lower plate's is
     * reported.
     */
    struct PlateForces
    {
      double upper = 0;
      double lower = 0;

      /// Adds @p force to the plate @p plate of @p plates.
      void
      add(const RigidPlate &plate, const PlatePair &plates, const double force)
      {
        (plate.side == plates.upper.side ? upper : lower) += force;
      }

      /// The sums over all ranks of @p comm.
      PlateForces
      summed(const MPI_Comm comm) const;

      /// The lower plate's force: with a symmetry plane at mid-height
      /// (@p mirrored: octant, quadrant) the computed part meets the upper
      /// plate only and the lower plate carries its mirror image.
      double
      reported_lower(const bool mirrored) const
      {
        return mirrored ? upper : lower;
      }
    };

    /**
     * Parameters of the contact law (subsection "Contact") and the penalty
     * stiffness derived from them.
     */
    struct ContactParameters
    {
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);

      /// Penalty stiffness [Pa/m] for a reference modulus @p modulus and a
      /// mesh size @p h at the surface: penalty_factor * modulus / h.
      double
      normal_penalty(const double modulus, const double h) const
      {
        return penalty_factor * modulus / h;
      }

      Friction friction       = Friction::frictionless;
      double   penalty_factor = 1000;
    };
  } // namespace Contact
} // namespace Spheroid

#endif
