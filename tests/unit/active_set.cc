// Checks Spheroid::Contact::ActiveSet, the plates' active set on an immersed
// surface, with Spheroid::Contact::held_contact_response and PlateForces, in
// 2D and 3D, on a row of 6 surface points under the upper plate and 2 over
// the lower one:
//  - the step's first iterate holds the penetrating points and, of the
//    others, those whose nearest remembered point was held (none in the
//    first step); it counts no switches;
//  - a later iterate holds the penetrating points only and counts the
//    points that changed;
//  - remember() keeps each plate's final set apart: the next step's first
//    iterate recalls it for nearby points, not for far ones;
//  - held_contact_response equals plate_contact_response for a penetrating
//    point, and for a point with an open gap g < 0 pulls with the same law
//    (traction -side k g e_vertical, the same stiffness);
//  - plate_load is the penalty force k g, and PlateForces adds it to the
//    plate it belongs to and reports the lower plate's as the upper one's
//    mirror with a symmetry plane at mid-height.

#include <deal.II/base/logstream.h>
#include <deal.II/base/point.h>

#include <spheroid/contact/active_set.h>
#include <spheroid/contact/plate_contact.h>

#include <fstream>
#include <string>
#include <vector>

#include "check_tools.h"

using namespace dealii;
using namespace Spheroid::Contact;
using UnitTest::check;

namespace
{
  template <int dim>
  Point<dim>
  point(const double x, const double z)
  {
    Point<dim> p;
    p[0]       = x;
    p[dim - 1] = z;
    return p;
  }

  template <int dim>
  void
  test_active_set()
  {
    deallog << "ActiveSet<" << dim << ">" << std::endl;
    const double       h = 1e-6;
    ActiveSet<dim>     set;
    std::vector<bool>  held;
    const unsigned int n       = 8; // points 0-5 upper plate, 6-7 lower plate
    auto               iterate = [&](const bool               first,
                       const std::vector<bool> &through,
                       const double             shift) {
      set.begin_iterate(first);
      held.clear();
      for (unsigned int i = 0; i < n; ++i)
        held.push_back(set.hold(
          point<dim>(i * 10 * h + shift, 0), i < 6 ? 0 : 1, through[i], h));
    };

    iterate(true, {true, true, false, false, false, false, true, false}, 0);
    check("  first step, first iterate: the penetrating points",
          held == std::vector<bool>{1, 1, 0, 0, 0, 0, 1, 0} &&
            set.n_switched() == 0);
    iterate(false, {true, true, true, false, false, false, false, false}, 0);
    check("  later iterate: the penetrating points, 2 switched",
          held == std::vector<bool>{1, 1, 1, 0, 0, 0, 0, 0} &&
            set.n_switched() == 2);
    iterate(false, {true, true, true, false, false, false, false, false}, 0);
    check("  an unchanged iterate switches none", set.n_switched() == 0);
    set.remember();

    // The next step's surface, moved by 0.3 h: points 0-2 were held.
    iterate(true,
            {false, false, false, false, true, false, false, false},
            0.3 * h);
    check("  next step: remembered points held, plus the penetrating",
          held == std::vector<bool>{1, 1, 1, 0, 1, 0, 0, 0});
    iterate(false, {false, true, false, false, true, false, false, false}, 0);
    check("  ... and freed by the next iterate unless penetrating",
          held == std::vector<bool>{0, 1, 0, 0, 1, 0, 0, 0} &&
            set.n_switched() == 2);
    set.remember();
    check("  the memory keeps the plates apart",
          set.memory()[0].stored_points().size() == 6 &&
            set.memory()[1].stored_points().size() == 2);

    // Far from every remembered point: nothing is recalled.
    iterate(true, std::vector<bool>(n, false), 5 * h);
    check("  points far from the last surface recall nothing",
          held == std::vector<bool>(n, false));
  }



  template <int dim>
  void
  test_held_law(const int side)
  {
    deallog << "held_contact_response<" << dim << ">, side " << side
            << std::endl;
    const double     k = 3e9;
    const RigidPlate plate{1e-4, side};
    for (const Friction friction : {Friction::frictionless, Friction::sticking})
      {
        const Point<dim> anchor  = point<dim>(2e-6, 1e-4);
        const Point<dim> through = point<dim>(3e-6, 1e-4 + side * 2e-7);
        const auto       a =
          plate_contact_response(plate, through, anchor, k, friction);
        const auto b =
          held_contact_response(plate, through, anchor, k, friction);
        check("  penetrating: the same as plate_contact_response",
              (a.traction - b.traction).norm() +
                    (a.stiffness - b.stiffness).norm() * 1e-7 <
                  1e-12 * k * 2e-7 &&
                b.in_contact);
        const Point<dim> open = point<dim>(3e-6, 1e-4 - side * 2e-7);
        const auto c = held_contact_response(plate, open, anchor, k, friction);
        check("  open gap: the same law pulls",
              std::abs(c.traction[dim - 1] - side * k * 2e-7) <
                  1e-9 * k * 2e-7 &&
                (c.stiffness - b.stiffness).norm() == 0);
        check("  plate_load = k g",
              std::abs(plate_load(plate, b) - k * 2e-7) < 1e-9 * k * 2e-7);
      }
  }



  void
  test_plate_forces()
  {
    deallog << "PlateForces" << std::endl;
    PlatePair plates;
    plates.upper   = RigidPlate{1, +1};
    plates.plates  = {plates.upper, RigidPlate{-1, -1}};
    plates.present = true;
    PlateForces forces;
    forces.add(plates.plates[0], plates, 2);
    forces.add(plates.plates[1], plates, 3);
    forces.add(plates.plates[0], plates, 0.5);
    check("  each plate's sum", forces.upper == 2.5 && forces.lower == 3);
    check("  the lower plate reported as computed, or as the mirror",
          forces.reported_lower(false) == 3 &&
            forces.reported_lower(true) == 2.5);
  }
} // namespace



int
main()
{
  std::ofstream logfile("output");
  deallog.attach(logfile, /*print_job_id=*/false);
  deallog.depth_console(0);

  test_active_set<2>();
  test_active_set<3>();
  for (const int side : {+1, -1})
    {
      test_held_law<2>(side);
      test_held_law<3>(side);
    }
  test_plate_forces();
}
