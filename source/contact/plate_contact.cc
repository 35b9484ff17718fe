#include <deal.II/base/mpi.h>

#include <spheroid/contact/plate_contact.h>

namespace Spheroid
{
  namespace Contact
  {
    template <int dim>
    ContactResponse<dim>
    plate_contact_response(const RigidPlate         &plate,
                           const dealii::Point<dim> &x,
                           const dealii::Point<dim> &anchor,
                           const double              normal_penalty,
                           const Friction            friction)
    {
      if (plate.penetration(x) > 0)
        return held_contact_response(
          plate, x, anchor, normal_penalty, friction);
      ContactResponse<dim> response;
      response.penetration = plate.penetration(x);
      response.in_contact  = false;
      return response;
    }



    template <int dim>
    ContactResponse<dim>
    held_contact_response(const RigidPlate         &plate,
                          const dealii::Point<dim> &x,
                          const dealii::Point<dim> &anchor,
                          const double              normal_penalty,
                          const Friction            friction)
    {
      ContactResponse<dim> response;
      response.penetration = plate.penetration(x);
      response.in_contact  = true;

      // The plate pushes the point back along -side * e_vertical.
      const unsigned int vertical = dim - 1;
      response.traction[vertical] =
        -plate.side * normal_penalty * response.penetration;
      response.stiffness[vertical][vertical] = -normal_penalty;

      if (friction == Friction::sticking)
        for (unsigned int d = 0; d < vertical; ++d)
          {
            response.traction[d]     = -normal_penalty * (x[d] - anchor[d]);
            response.stiffness[d][d] = -normal_penalty;
          }
      return response;
    }



    void
    ContactParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Contact");
      prm.declare_entry("Friction",
                        "frictionless",
                        dealii::Patterns::Selection("frictionless|sticking"),
                        "Tangential law between plate and sample: "
                        "frictionless, or sticking (a point that touches a "
                        "plate stays where it touched it until it leaves "
                        "the plate).");
      prm.declare_entry("Penalty factor",
                        "1000",
                        dealii::Patterns::Double(0),
                        "Dimensionless penalty: the plate stiffness is this "
                        "factor times Young's modulus over the surface mesh "
                        "size [Pa/m]. Larger means less penetration and a "
                        "stiffer system.");
      prm.leave_subsection();
    }



    void
    ContactParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Contact");
      friction       = (prm.get("Friction") == "sticking" ? Friction::sticking :
                                                            Friction::frictionless);
      penalty_factor = prm.get_double("Penalty factor");
      AssertThrow(penalty_factor > 0,
                  dealii::ExcMessage(
                    "Contact/Penalty factor must be positive."));
      prm.leave_subsection();
    }



    PlateForces
    PlateForces::summed(const MPI_Comm comm) const
    {
      PlateForces sum;
      sum.upper = dealii::Utilities::MPI::sum(upper, comm);
      sum.lower = dealii::Utilities::MPI::sum(lower, comm);
      return sum;
    }



    template ContactResponse<2>
    held_contact_response(const RigidPlate &,
                          const dealii::Point<2> &,
                          const dealii::Point<2> &,
                          double,
                          Friction);
    template ContactResponse<3>
    held_contact_response(const RigidPlate &,
                          const dealii::Point<3> &,
                          const dealii::Point<3> &,
                          double,
                          Friction);
    template ContactResponse<2>
    plate_contact_response(const RigidPlate &,
                           const dealii::Point<2> &,
                           const dealii::Point<2> &,
                           double,
                           Friction);
    template ContactResponse<3>
    plate_contact_response(const RigidPlate &,
                           const dealii::Point<3> &,
                           const dealii::Point<3> &,
                           double,
                           Friction);
  } // namespace Contact
} // namespace Spheroid
