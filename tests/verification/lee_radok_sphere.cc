// Checks the 3D solid at small compression against the viscoelastic Hertz
// solution of Lee and Radok (1960) for a sphere between two rigid plates,
// each plate indenting by delta = d/2:
//   F(t) = (16/9) sqrt(R) int_0^t E(t - s) d/ds[delta(s)^(3/2)] ds,
//   E(t) = E0 (alpha + (1 - alpha) e^(-t/lambda1))     (nu = 0.5).
// Hertz is the leading term in a/R (a = sqrt(R delta), the contact radius);
// a finite sphere deviates from it by O(a/R).  So the test asserts
//  1. the force of the elastic sphere (alpha = 1) is within 0.5 a/R of Hertz
//     at every step (the deviation vanishes as the compression does), and
//  2. the viscoelastic sphere relaxes as Lee-Radok says: the ratio of its
//     force to the elastic sphere's, on the same mesh, equals the Lee-Radok
//     ratio F_LR / F_Hertz within 1 % (the geometric correction cancels).
// The mesh is refined towards the first-contact point so that the contact
// radius spans several cells.

#include "verification_tools.h"

#include <fstream>

using namespace dealii;

namespace
{
  constexpr double R = 110e-6, E0 = 9e3, speed = 3e-6;

  /// int_0^t E(t - s)/E0 d/ds[(s speed/2)^(3/2)] ds, by Simpson's rule after
  /// s = u^2 (which removes the square-root singularity).
  double
  hereditary_integral(const double t, const double alpha, const double lambda)
  {
    const unsigned int n   = 2000;
    const double       h   = std::sqrt(t) / n;
    double             sum = 0;
    for (unsigned int i = 0; i <= n; ++i)
      {
        const double u      = i * h;
        const double weight = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
        const double modulus =
          alpha + (1 - alpha) * std::exp(-(t - u * u) / lambda);
        // d/ds s^(3/2) ds = (3/2) s^(1/2) ds = 3 u^2 du
        sum += weight * modulus * 3 * u * u;
      }
    return std::pow(speed / 2, 1.5) * sum * h / 3;
  }

  double
  lee_radok_force(const double t, const double alpha, const double lambda)
  {
    return 16. / 9. * E0 * std::sqrt(R) * hereditary_integral(t, alpha, lambda);
  }

  std::string
  scene(const std::string &directory, const double alpha)
  {
    return "set Output directory = " + directory +
           "\nsubsection Material\n set Alpha = " + std::to_string(alpha) +
           "\nend\n" + R"(
      set Dimension = 3
      subsection Geometry
        set Shape = sphere
        set Radius = 110e-6
        set Global refinement = 1
        set Contact refinement levels = 3
        set Contact refinement radius = 0.2
      end
      subsection Loading
        set Plate speed = 3e-6
        set Compression time = 1.5
        set Hold time = 0
        set Release = none
        set End time = 1.5
      end
      subsection Time stepping
        set Time step = 0.25
      end
      subsection Output
        set Write fields = false
      end)";
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                    logfile("output");
  deallog.attach(logfile);
  deallog.depth_console(0);

  const double alpha = 0.2, lambda = 10;
  const auto   elastic      = Testing::run_scene(scene("elastic", 1.));
  const auto   viscoelastic = Testing::run_scene(scene("viscoelastic", alpha));

  const std::vector<double> &times       = elastic.column("time");
  double                     worst_hertz = 0, worst_relaxation = 0;
  for (unsigned int i = 1; i < times.size(); ++i)
    {
      const double t             = times[i];
      const double delta         = speed * t / 2;
      const double contact_ratio = std::sqrt(delta / R); // a / R
      const double hertz         = lee_radok_force(t, 1, lambda);
      const double hertz_deviation =
        std::abs(elastic.column("force")[i] / hertz - 1);
      const double relaxation_deviation = std::abs(
        (viscoelastic.column("force")[i] / elastic.column("force")[i]) /
          (lee_radok_force(t, alpha, lambda) / hertz) -
        1);
      std::cout << "  t = " << t << "  a/R = " << contact_ratio
                << "  |F/F_Hertz - 1| = " << hertz_deviation
                << "  relaxation ratio error = " << relaxation_deviation
                << std::endl;
      worst_hertz      = std::max(worst_hertz, hertz_deviation / contact_ratio);
      worst_relaxation = std::max(worst_relaxation, relaxation_deviation);
    }
  Testing::check_below("max |F/F_Hertz - 1| / (a/R), elastic sphere",
                       worst_hertz,
                       0.5);
  Testing::check_below("max relative error of the relaxation ratio",
                       worst_relaxation,
                       0.01);
  Testing::check_below(
    "max |volume change|, viscoelastic sphere",
    Testing::max_difference(viscoelastic.column("volume_change"),
                            std::vector<double>(times.size(), 0.),
                            1.),
    1e-3);
}
