// Checks Spheroid::Contact::ContactSetMemory, which carries the fluid's
// contact set from one step's surface to the next by proximity, in 2D and
// 3D:
//  - nothing stored (never, after clear(), or after remembering no points)
//    recalls nothing;
//  - a point recalls the state of the stored point nearest to it, over a
//    grid of stored points with a known pattern, for points displaced by
//    less than half the spacing;
//  - no stored point within the radius recalls nothing;
//  - remembering again forgets the old points.

#include <deal.II/base/logstream.h>
#include <deal.II/base/point.h>

#include <spheroid/contact/contact_set_memory.h>

#include <fstream>
#include <string>
#include <vector>

#include "check_tools.h"

using namespace dealii;
using Spheroid::Contact::ContactSetMemory;
using UnitTest::check;

namespace
{
  // A grid of n^(dim-1) points on the plane x[dim-1] = 0 with spacing h,
  // pushed where the first coordinate's index is below n/2 (a contact patch
  // and the free surface beside it).
  template <int dim>
  void
  make_grid(const unsigned int       n,
            const double             h,
            std::vector<Point<dim>> &points,
            std::vector<bool>       &pushed)
  {
    const unsigned int n_points = (dim == 2 ? n : n * n);
    for (unsigned int i = 0; i < n_points; ++i)
      {
        Point<dim> x;
        x[0] = h * (i % n);
        if (dim == 3)
          x[1] = h * (i / n);
        points.push_back(x);
        pushed.push_back(i % n < n / 2);
      }
  }



  template <int dim>
  void
  test()
  {
    deallog << dim << "D" << std::endl;
    const double       h = 1e-6;
    const unsigned int n = 10;

    ContactSetMemory<dim> memory;
    check("  nothing stored recalls nothing",
          !memory.recall(Point<dim>(), 1.).has_value());

    std::vector<Point<dim>> points;
    std::vector<bool>       pushed;
    make_grid<dim>(n, h, points, pushed);
    memory.remember(points, pushed);

    // Displaced by (0.3, -0.2, 0.1) h: the nearest stored point is the one
    // it came from.
    Point<dim> shift;
    shift[0]       = 0.3 * h;
    shift[dim - 1] = 0.1 * h;
    if (dim == 3)
      shift[1] = -0.2 * h;
    unsigned int wrong = 0, missing = 0;
    for (unsigned int i = 0; i < points.size(); ++i)
      {
        const auto state = memory.recall(points[i] + shift, h);
        if (!state)
          ++missing;
        else if (*state != pushed[i])
          ++wrong;
      }
    check("  every displaced point recalls its own state",
          wrong == 0 && missing == 0,
          std::to_string(wrong) + " wrong, " + std::to_string(missing) +
            " missing");

    Point<dim> far;
    far[dim - 1] = 2 * h;
    check("  no stored point within the radius recalls nothing",
          !memory.recall(far, h).has_value());
    check("  the same point with a larger radius recalls the nearest",
          memory.recall(far, 3 * h).value_or(false) == true);

    // Remember all free: the old states are gone.
    memory.remember(points, std::vector<bool>(points.size(), false));
    check("  remembering again forgets the old states",
          memory.recall(points[0], h).value_or(true) == false);

    memory.remember({}, {});
    check("  remembering no points recalls nothing",
          !memory.recall(points[0], h).has_value());
    memory.remember(points, pushed);
    memory.clear();
    check("  nothing after clear()", !memory.recall(points[0], h).has_value());
  }
} // namespace



int
main()
{
  std::ofstream logfile("output");
  deallog.attach(logfile, /*print_job_id=*/false);
  deallog.depth_console(0);

  test<2>();
  test<3>();
}
