// Checks the fluid branch of Verification::HomogeneousCompression (the exact
// solution the fluid model will be verified against) on a cylinder,
// H0 = 200 um, A0 = pi (100 um)^2, E0 = 9 kPa, alpha = 0.2, lambda1 = 10 s:
//  - small strain (plate speed 3e-10 m/s, 5e-5 strain at 36 s), beta = 0.2,
//    against the linear closed form F = 3 A0 [G_inf e + G_m lambda1 r
//    (1 - e^-t/lambda1) + eta_s r] in compression (r = speed/H0, e = r t)
//    and F = 3 A0 [G_inf e_c + G_m lambda1 r (1 - e^-t_c/lambda1)
//    e^-(t-t_c)/lambda1] in the hold;
//  - beta -> 0: the fluid solution tends to the solid one (the same law
//    without the dashpot) over the whole paper protocol with slow and with
//    instantaneous release, the gap shrinking in proportion to beta;
//  - the dashpot keeps the recovery continuous: no height jump at an
//    instantaneous release with beta = 0.2, unlike the solid.

#include <deal.II/base/logstream.h>
#include <deal.II/base/numbers.h>

#include <spheroid/core/material_parameters.h>
#include <spheroid/loading/loading_schedule.h>
#include <spheroid/verification/homogeneous_compression.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <vector>

#include "check_tools.h"

using namespace dealii;
using UnitTest::check;
using namespace Spheroid;
using Verification::HomogeneousCompression;
using Verification::HomogeneousState;

namespace
{
  const double H0 = 200e-6;
  const double A0 = numbers::PI * 100e-6 * 100e-6;

  MaterialParameters
  material(const double beta)
  {
    MaterialParameters m;
    m.youngs_modulus  = 9e3;
    m.poissons_ratio  = 0.5;
    m.alpha           = 0.2;
    m.relaxation_time = 10;
    m.beta            = beta;
    return m;
  }

  Loading::LoadingSchedule
  schedule(const std::string &release, const double speed = 3e-6)
  {
    Loading::LoadingSchedule s;
    s.plate_speed = speed;
    s.release     = release == "slow" ? Loading::Release::slow :
                                        Loading::Release::instantaneous;
    return s;
  }

  std::vector<double>
  times(const double step)
  {
    std::vector<double> t;
    for (double x = 0; x <= 132 + 1e-9; x += step)
      t.push_back(x);
    return t;
  }

  /// Largest force difference over the peak of the reference, largest
  /// height difference over H0.
  std::pair<double, double>
  difference(const std::vector<HomogeneousState> &a,
             const std::vector<HomogeneousState> &b)
  {
    double peak = 0, force = 0, height = 0;
    for (unsigned int i = 0; i < a.size(); ++i)
      {
        peak   = std::max(peak, std::abs(b[i].force));
        force  = std::max(force, std::abs(a[i].force - b[i].force));
        height = std::max(height, std::abs(a[i].height - b[i].height));
      }
    return {force / peak, height / H0};
  }
} // namespace

int
main()
{
  std::ofstream logfile("output");
  deallog.attach(logfile, /*print_job_id=*/false);
  deallog.depth_console(0);

  {
    deallog << "small strain, beta = 0.2" << std::endl;
    const double        speed = 3e-10, rate = speed / H0, lambda = 10, tc = 36;
    const double        G0 = 3000, G_inf = 600, G_m = 0.8 * 0.8 * G0;
    const double        eta_s = 0.8 * 0.2 * lambda * G0;
    std::vector<double> t;
    for (double x = 2; x <= 96 + 1e-9; x += 2)
      t.push_back(x);
    const auto states = HomogeneousCompression::for_fluid(
                          material(0.2), schedule("slow", speed), false, H0, A0)
                          .solve(t);
    double worst = 0;
    for (const HomogeneousState &s : states)
      {
        const double linear =
          s.time <= tc ?
            3 * A0 *
              (G_inf * rate * s.time +
               G_m * lambda * rate * (1 - std::exp(-s.time / lambda)) +
               eta_s * rate) :
            3 * A0 *
              (G_inf * rate * tc + G_m * lambda * rate *
                                     (1 - std::exp(-tc / lambda)) *
                                     std::exp(-(s.time - tc) / lambda));
        worst = std::max(worst, std::abs(s.force - linear) / linear);
      }
    check("  force against the linear viscoelastic closed form", worst, 2e-4);
  }

  for (const std::string release : {"slow", "instantaneous"})
    {
      deallog << "beta -> 0, " << release << " release" << std::endl;
      const auto solid =
        HomogeneousCompression(material(0), schedule(release), false, H0, A0)
          .solve(times(0.5));
      const auto gap = [&](const double beta) {
        return difference(HomogeneousCompression::for_fluid(
                            material(beta), schedule(release), false, H0, A0)
                            .solve(times(0.5)),
                          solid);
      };
      const auto fine = gap(1e-3), coarse = gap(2e-3);
      check("  beta = 1e-3: force within 0.5 % of the solid's peak",
            fine.first,
            5e-3);
      check("  beta = 1e-3: height within 0.5 % of H0", fine.second, 5e-3);
      check("  force gap halves with beta",
            std::abs(coarse.first / fine.first - 2) < 0.2);
    }

  {
    deallog << "instantaneous release, beta = 0.2" << std::endl;
    const std::vector<double> t = {96, 96.001, 96.5};
    const auto                fluid =
      HomogeneousCompression::for_fluid(
        material(0.2), schedule("instantaneous"), false, H0, A0)
        .solve(t);
    const auto solid = HomogeneousCompression(
                         material(0), schedule("instantaneous"), false, H0, A0)
                         .solve(t);
    check("  fluid height 1 ms after the release within 0.1 um",
          std::abs(fluid[1].height - fluid[0].height) < 1e-7);
    check("  solid height jumps by more than 10 um",
          solid[1].height - solid[0].height > 1e-5);
    check("  fluid force vanishes (round-off) once the plates are gone",
          std::max(std::abs(fluid[1].force), std::abs(fluid[2].force)) /
            fluid[0].force,
          1e-12);
  }
}
