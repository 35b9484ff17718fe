// Checks Verification::DropRelaxation, the exact shape relaxation of a
// slightly deformed drop of the fluid law in vacuum (R = 100 um,
// gamma = 1 mN/m unless said):
//  - D(0) / D0 = 1: the amplitudes and the arrested part add up to one, for
//    the paper's law, with remodelling, and without solvent viscosity
//    (beta = 0, where D jumps to G0 / (G0 + k) at once), to 1e-12;
//  - two exponentials for the paper's law, three with remodelling, all
//    negative, each root of P(s) + k to round-off;
//  - the exponential sum against an independent time integration of the
//    modal equations (classical Runge-Kutta on eta_s D' + sum sigma_j +
//    G_inf (D - D0) + k D = 0, sigma_j' + sigma_j / lambda_j = G_j D', with
//    10^5 steps), to 1e-9 at six times, for both laws;
//  - the Newtonian limit (alpha = 0, lambda1 = 1e-6 s): one slow exponent at
//    -20/19 gamma / (eta R), eta = G0 lambda1, to 1e-5 (Taylor 1932,
//    Rallison 1984);
//  - the arrest: G_inf / (G_inf + k) for the paper's law, 0 with
//    remodelling; the paper's spheroid (R = 110 um, E0 = 9 kPa,
//    alpha = 0.2) keeps 98.4 % of its deformation at 1 mN/m and 75.8 % at
//    20 mN/m.

#include <deal.II/base/logstream.h>

#include <spheroid/core/material_parameters.h>
#include <spheroid/verification/drop_relaxation.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <vector>

#include "check_tools.h"

using namespace dealii;
using Spheroid::MaterialParameters;
using Spheroid::Verification::DropRelaxation;
using UnitTest::check;
using UnitTest::rounded;

namespace
{
  const double R = 100e-6, gamma_s = 1e-3;

  MaterialParameters
  drop_material(const double remodelling_time)
  {
    MaterialParameters material;
    material.youngs_modulus   = 60;
    material.alpha            = 0.5;
    material.beta             = 0.9;
    material.relaxation_time  = 1;
    material.remodelling_time = remodelling_time;
    return material;
  }

  /// D(t) / D0 from the modal equations by classical Runge-Kutta; written
  /// from the law, not from DropRelaxation.
  std::vector<double>
  integrate_modes(const MaterialParameters  &material,
                  const std::vector<double> &times)
  {
    const double G0    = material.youngs_modulus / 3;
    const double alpha = material.alpha, beta = material.beta;
    const double lambda1  = material.relaxation_time;
    const double eta_s    = (1 - alpha) * beta * lambda1 * G0;
    const double G_m      = (1 - alpha) * (1 - beta) * G0;
    const double k        = 20 * gamma_s / (19 * R);
    const bool   remodels = std::isfinite(material.remodelling_time);
    const double G_inf    = remodels ? 0 : alpha * G0;
    const double G_r      = remodels ? alpha * G0 : 0;
    const double lambda_r = remodels ? material.remodelling_time : 1;
    // y = (D, sigma_m, sigma_r), D0 = 1.
    using State     = std::array<double, 3>;
    const auto rate = [&](const State &y) {
      const double dD = -(y[1] + y[2] + G_inf * (y[0] - 1) + k * y[0]) / eta_s;
      return State{{dD, G_m * dD - y[1] / lambda1, G_r * dD - y[2] / lambda_r}};
    };
    const auto combine = [](const State &y, const State &d, const double h) {
      return State{{y[0] + h * d[0], y[1] + h * d[1], y[2] + h * d[2]}};
    };
    std::vector<double> values;
    State               y{{1, 0, 0}};
    double              t = 0;
    for (const double end : times)
      {
        const unsigned int n = 100000;
        const double       h = (end - t) / n;
        for (unsigned int i = 0; i < n; ++i)
          {
            const State k1 = rate(y);
            const State k2 = rate(combine(y, k1, h / 2));
            const State k3 = rate(combine(y, k2, h / 2));
            const State k4 = rate(combine(y, k3, h));
            for (unsigned int c = 0; c < 3; ++c)
              y[c] += h / 6 * (k1[c] + 2 * k2[c] + 2 * k3[c] + k4[c]);
          }
        t = end;
        values.push_back(y[0]);
      }
    return values;
  }

  void
  check_law(const std::string &name, const MaterialParameters &material)
  {
    deallog << name << std::endl;
    const DropRelaxation drop(material, R, gamma_s);
    const auto          &s = drop.exponents();
    deallog << "  k = " << rounded(drop.restoring_modulus())
            << " Pa, exponents";
    for (const double x : s)
      deallog << ' ' << rounded(x);
    deallog << " /s, arrested " << rounded(drop.arrested_ratio()) << std::endl;
    check("  all exponents negative",
          std::all_of(s.begin(), s.end(), [](double x) { return x < 0; }));
    double worst_root = 0;
    for (const double x : s)
      worst_root =
        std::max(worst_root,
                 std::abs(drop.response(x) + drop.restoring_modulus()) /
                   drop.restoring_modulus());
    check("  |P(s_i) + k| / k", worst_root, 1e-10);
    check("  |D(0) / D0 - 1|", std::abs(drop.deformation_ratio(0) - 1), 1e-12);

    const std::vector<double> times = {0.1, 0.5, 1, 2, 5, 20};
    const std::vector<double> ode   = integrate_modes(material, times);
    double                    worst = 0;
    for (unsigned int i = 0; i < times.size(); ++i)
      worst =
        std::max(worst, std::abs(drop.deformation_ratio(times[i]) - ode[i]));
    check("  max |D / D0 - Runge-Kutta| at t = 0.1 to 20 s", worst, 1e-9);
  }
} // namespace



int
main()
{
  std::ofstream logfile("output");
  deallog.attach(logfile);
  deallog.depth_console(0);

  const double infinity = std::numeric_limits<double>::infinity();
  {
    const MaterialParameters material = drop_material(infinity);
    check_law("paper's law (E0 = 60 Pa, alpha = 0.5, beta = 0.9, lambda1 = 1 "
              "s)",
              material);
    const DropRelaxation drop(material, R, gamma_s);
    check("  two exponentials", drop.exponents().size() == 2);
    const double G_inf = 10, k = 20 * gamma_s / (19 * R);
    check("  arrested = G_inf / (G_inf + k)",
          std::abs(drop.arrested_ratio() - G_inf / (G_inf + k)),
          1e-14);
  }
  {
    const MaterialParameters material = drop_material(2);
    check_law("with remodelling (lambda_r = 2 s)", material);
    const DropRelaxation drop(material, R, gamma_s);
    check("  three exponentials", drop.exponents().size() == 3);
    check("  arrested = 0", drop.arrested_ratio() == 0);
    check("  D(200 s) / D0 below 1e-12",
          std::abs(drop.deformation_ratio(200)) < 1e-12);
  }
  {
    deallog << "no solvent viscosity (beta = 0)" << std::endl;
    MaterialParameters material = drop_material(infinity);
    material.beta               = 0;
    const DropRelaxation drop(material, R, gamma_s);
    const double         G0 = 20, k = drop.restoring_modulus();
    check("  one exponential", drop.exponents().size() == 1);
    check("  D(0+) / D0 = G0 / (G0 + k)",
          std::abs(drop.deformation_ratio(0) - G0 / (G0 + k)),
          1e-12);
  }
  {
    deallog << "Newtonian limit (alpha = 0, lambda1 = 1e-6 s)" << std::endl;
    MaterialParameters material = drop_material(infinity);
    material.alpha              = 0;
    material.relaxation_time    = 1e-6;
    material.youngs_modulus     = 3e6; // eta = G0 lambda1 = 1 Pa s
    const DropRelaxation drop(material, R, gamma_s);
    const double         exact = -20. / 19 * gamma_s / (1 * R);
    check("  slow exponent / (-20/19 gamma / (eta R)) - 1",
          std::abs(drop.exponents().back() / exact - 1),
          1e-5);
    check("  its amplitude 1", std::abs(drop.amplitudes().back() - 1), 1e-5);
  }
  {
    deallog << "the paper's spheroid (R = 110 um, E0 = 9 kPa, alpha = 0.2)"
            << std::endl;
    const MaterialParameters paper;
    for (const double gamma : {1e-3, 20e-3})
      deallog << "  arrested at " << rounded(gamma * 1e3) << " mN/m: "
              << rounded(DropRelaxation(paper, 110e-6, gamma).arrested_ratio())
              << std::endl;
  }
}
