// Checks Spheroid::Contact::plate_contact_response for an upper (side +1) and
// a lower (side -1) rigid plate, frictionless and sticking, in 2D and 3D:
//  - an open gap (and a point exactly on the plate) gives no traction and no
//    stiffness;
//  - a penetrating point gets the normal traction -side k g e_vertical
//    (k = penalty, g = penetration, written out here) and, with sticking
//    friction only, the tangential traction -k (x - anchor);
//  - the traction is minus the gradient of the penalty energy
//    k/2 g^2 (+ k/2 |x - anchor|_tangential^2 when sticking), by central
//    finite differences, i.e. it pushes the point out of the plate;
//  - the stiffness equals central finite differences of the traction in x.
// Also ContactParameters::normal_penalty and reading the "Contact" entries
// (without relying on the default penalty factor).

#include <deal.II/base/logstream.h>
#include <deal.II/base/parameter_handler.h>

#include <spheroid/contact/plate_contact.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "check_tools.h"

using namespace dealii;
using UnitTest::check;
using UnitTest::rounded;
using namespace Spheroid::Contact;

namespace
{



  // The penalty energy whose negative gradient the traction must be.
  template <int dim>
  double
  penalty_energy(const RigidPlate &plate,
                 const Point<dim> &x,
                 const Point<dim> &anchor,
                 const double      k,
                 const Friction    friction)
  {
    const double g = plate.side * (x[dim - 1] - plate.position);
    if (g <= 0)
      return 0;
    double energy = 0.5 * k * g * g;
    if (friction == Friction::sticking)
      for (unsigned int d = 0; d < dim - 1; ++d)
        energy += 0.5 * k * (x[d] - anchor[d]) * (x[d] - anchor[d]);
    return energy;
  }



  template <int dim>
  void
  test(const int side, const Friction friction)
  {
    deallog << dim << "D, " << (side > 0 ? "upper" : "lower") << " plate, "
            << (friction == Friction::sticking ? "sticking" : "frictionless")
            << std::endl;

    // Plates 100 um above and below the origin.
    const RigidPlate plate{side > 0 ? 1e-4 : -1e-4, side};
    // Penalty factor 100, a modulus of 9 kPa, a surface mesh of 10 um.
    ContactParameters parameters;
    parameters.penalty_factor = 100;
    const double k            = parameters.normal_penalty(9e3, 1e-5);

    Point<dim> anchor;
    for (unsigned int d = 0; d < dim - 1; ++d)
      anchor[d] = 2e-5 + 1e-5 * d;

    // A point that slid 3e-7 m (and -2e-7 m) away from its anchor.
    Point<dim> x = anchor;
    for (unsigned int d = 0; d < dim - 1; ++d)
      x[d] += (d == 0 ? 3e-7 : -2e-7);

    // An open gap of 1 um, and a point exactly on the plate: no force even
    // away from the anchor.
    for (const double gap : {1e-6, 0.})
      {
        x[dim - 1] = plate.position - side * gap;
        const ContactResponse<dim> r =
          plate_contact_response(plate, x, anchor, k, friction);
        check("  gap " + rounded(gap) +
                ": not in contact, zero traction and stiffness",
              !r.in_contact && r.traction.norm() == 0 &&
                r.stiffness.norm() == 0 &&
                std::abs(r.penetration + gap) < 1e-18);
      }

    // The same point 2e-7 m through the plate.
    const double g = 2e-7;
    x[dim - 1]     = plate.position + side * g;
    const ContactResponse<dim> r =
      plate_contact_response(plate, x, anchor, k, friction);

    Tensor<1, dim> expected;
    expected[dim - 1] = -side * k * g;
    if (friction == Friction::sticking)
      for (unsigned int d = 0; d < dim - 1; ++d)
        expected[d] = -k * (x[d] - anchor[d]);
    check("  in contact with penetration 2e-7 m",
          r.in_contact && std::abs(r.penetration - g) < 1e-9 * g);
    check("  traction = -side k g e_vertical" +
            std::string(friction == Friction::sticking ?
                          " - k (x - anchor)_tangential" :
                          ", no tangential part") +
            " (rel.)",
          (r.traction - expected).norm() / expected.norm(),
          1e-8);
    std::ostringstream traction;
    for (unsigned int d = 0; d < dim; ++d)
      traction << ' ' << rounded(r.traction[d]);
    deallog << "  traction [Pa]:" << traction.str() << std::endl;

    // Finite differences of the energy and of the traction.  The step is
    // small against the penetration, so the point stays in contact.
    const double   step = 1e-9;
    Tensor<1, dim> minus_energy_gradient;
    Tensor<2, dim> stiffness_fd;
    for (unsigned int j = 0; j < dim; ++j)
      {
        Point<dim> x_plus = x, x_minus = x;
        x_plus[j] += step;
        x_minus[j] -= step;
        minus_energy_gradient[j] =
          -(penalty_energy(plate, x_plus, anchor, k, friction) -
            penalty_energy(plate, x_minus, anchor, k, friction)) /
          (2 * step);
        const Tensor<1, dim> traction_difference =
          (plate_contact_response(plate, x_plus, anchor, k, friction).traction -
           plate_contact_response(plate, x_minus, anchor, k, friction)
             .traction) /
          (2 * step);
        for (unsigned int i = 0; i < dim; ++i)
          stiffness_fd[i][j] = traction_difference[i];
      }
    check("  traction = -grad(penalty energy) by finite differences (rel.)",
          (r.traction - minus_energy_gradient).norm() / r.traction.norm(),
          1e-6);
    check("  stiffness matches finite differences of the traction (rel.)",
          (r.stiffness - stiffness_fd).norm() / r.stiffness.norm(),
          1e-6);
    deallog << "  stiffness trace [Pa/m]: " << rounded(trace(r.stiffness))
            << std::endl;
  }



  void
  test_parameters()
  {
    ContactParameters parameters;
    parameters.penalty_factor = 100;
    check("normal_penalty = factor E / h",
          std::abs(parameters.normal_penalty(9e3, 1e-5) - 9e10) / 9e10,
          1e-14);

    {
      // The defaults of the parameter file equal those of the class.
      ParameterHandler prm;
      ContactParameters::declare_parameters(prm);
      prm.parse_input_from_string("");
      ContactParameters       parsed;
      const ContactParameters defaults;
      parsed.friction       = Friction::sticking;
      parsed.penalty_factor = -1;
      parsed.parse_parameters(prm);
      check("default parameters equal the class defaults",
            parsed.friction == defaults.friction &&
              parsed.penalty_factor == defaults.penalty_factor);
    }

    ParameterHandler prm;
    ContactParameters::declare_parameters(prm);
    prm.parse_input_from_string("subsection Contact\n"
                                "  set Friction       = sticking\n"
                                "  set Penalty factor = 25\n"
                                "end\n");
    parameters.parse_parameters(prm);
    check("parameters read",
          parameters.friction == Friction::sticking &&
            parameters.penalty_factor == 25);
    deallog << "penalty for factor 25, E = 9 kPa, h = 2e-6 m: "
            << rounded(parameters.normal_penalty(9e3, 2e-6)) << " Pa/m"
            << std::endl;
  }
} // namespace



int
main()
{
  std::ofstream logfile("output");
  deallog.attach(logfile, /*print_job_id=*/false);
  deallog.depth_console(0);

  for (const int side : {+1, -1})
    for (const Friction friction : {Friction::frictionless, Friction::sticking})
      {
        test<2>(side, friction);
        test<3>(side, friction);
      }
  test_parameters();
}
