// Checks Spheroid::Fluid::FluidLaw<dim> (dim = 2, 3) for the paper's material
// (E0 = 9 kPa, alpha = 0.2, beta = 0.2, lambda1 = 10 s) against answers
// derived here by hand or integrated independently:
//  - the moduli G0 = E0/3, G_inf = alpha G0, G_m = (1-alpha)(1-beta) G0,
//    eta_s = (1-alpha) beta lambda1 G0 written out as numbers;
//  - extension (3D uniaxial L = e diag(1, -1/2, -1/2), 2D planar
//    L = e diag(1, -1)) from rest: B_ii = exp(2 L_ii t) and
//    A1_ii = a + (1 - a) exp((2 L_ii - 1/lambda1) t), a = 1/(1 - 2 lambda1
//    L_ii); the error at t = 20 s for dt = 0.5 s and its observed order under
//    halving dt (second order expected);
//  - shear start-up L = g e1 (x) e2: B = I + g t (e1e2 + e2e1) + (g t)^2 e1e1
//    is reproduced to round-off (the Cayley form is exact for shear),
//    A1_12 = lambda1 g (1 - e^-t/lambda1),
//    A1_11 = 1 + 2 (lambda1 g)^2 (1 - e^-t/lambda1 (1 + t/lambda1)), order 2;
//  - the paper's A2 (eqs. 18-19, integrated by RK4 with 20000 substeps for
//    the extension flow) equals (1 - k) B + k A1 (doc/fluid-model.md), and
//    alpha = 0 gives A2 = A1 (Oldroyd-B);
//  - lambda1 = 1e-4 s << dt = 0.5 s: steady shear stress
//    (eta_s + G_m lambda1) g + G_inf g t, steady extension
//    A1_11 - 1 = 2 lambda1 L_11 / (1 - 2 lambda1 L_11) to first order in
//    dt L;
//  - the Stokes predictor tau_start + L Q + Q L^T against the full update,
//    error shrinking as |dt L|^2;
//  - positive definiteness after five violent (dt |L| of order 1) but
//    admissible steps, and a step that is not admissible.

#include <deal.II/base/logstream.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <spheroid/core/material_parameters.h>
#include <spheroid/fluid/fluid_law.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <string>

#include "check_tools.h"
#include "fluid_law_cases.h"

using namespace dealii;
using UnitTest::check;
using UnitTest::extension;
using UnitTest::paper_material;
using UnitTest::rounded;
using namespace Spheroid;
using namespace Spheroid::Fluid;

namespace
{

  template <int dim>
  Tensor<2, dim>
  shear(const double rate)
  {
    Tensor<2, dim> L;
    L[0][1] = rate;
    return L;
  }

  /// Tensors after n steps of length dt from rest with a constant L.
  template <int dim>
  ElasticTensors<dim>
  integrate(FluidLaw<dim>        &law,
            const Tensor<2, dim> &L,
            const double          end_time,
            const double          dt)
  {
    law.set_time_step(dt);
    ElasticTensors<dim> tensors = ElasticTensors<dim>::identity();
    const unsigned int  n_steps = std::lround(end_time / dt);
    for (unsigned int n = 0; n < n_steps; ++n)
      tensors = law.updated_tensors(tensors, L);
    return tensors;
  }

  /// Classical RK4 for dX/dt = L X + X L^T + rhs(X, Y), from X = I.
  template <int dim>
  void
  runge_kutta(const Tensor<2, dim> &L,
              const double          end_time,
              const unsigned int    n_steps,
              const std::function<Tensor<2, dim>(const Tensor<2, dim> &,
                                                 const Tensor<2, dim> &)>
                             &rhs_of_A2, // given A2, A1
              const double    relaxation_time,
              Tensor<2, dim> &A1,
              Tensor<2, dim> &A2,
              Tensor<2, dim> &B)
  {
    const Tensor<2, dim> I = unit_symmetric_tensor<dim>();
    A1 = A2 = B    = I;
    const double h = end_time / n_steps;
    // The state (A1, A2, B) as one array of three tensors.
    using State = std::array<Tensor<2, dim>, 3>;
    auto rate   = [&](const State &s) {
      State r;
      r[0] = L * s[0] + s[0] * transpose(L) + (I - s[0]) / relaxation_time;
      r[1] = L * s[1] + s[1] * transpose(L) + rhs_of_A2(s[1], s[0]);
      r[2] = L * s[2] + s[2] * transpose(L);
      return r;
    };
    auto axpy = [](const State &x, const double a, const State &y) {
      State z;
      for (unsigned int k = 0; k < 3; ++k)
        z[k] = x[k] + a * y[k];
      return z;
    };
    State s = {I, I, I};
    for (unsigned int n = 0; n < n_steps; ++n)
      {
        const State k1 = rate(s);
        const State k2 = rate(axpy(s, h / 2, k1));
        const State k3 = rate(axpy(s, h / 2, k2));
        const State k4 = rate(axpy(s, h, k3));
        for (unsigned int k = 0; k < 3; ++k)
          s[k] += h / 6 * (k1[k] + 2 * k2[k] + 2 * k3[k] + k4[k]);
      }
    A1 = s[0];
    A2 = s[1];
    B  = s[2];
  }

  template <int dim>
  double
  smallest_eigenvalue(const SymmetricTensor<2, dim> &X)
  {
    const auto values = eigenvalues(X);
    return values[dim - 1];
  }



  template <int dim>
  void
  check_extension()
  {
    deallog << "extension, dim = " << dim << std::endl;
    FluidLaw<dim>        law(paper_material());
    const double         lambda = 10, rate = 0.03, end_time = 20;
    const Tensor<2, dim> L = extension<dim>(rate);

    // Relative error of the diagonal of A1 and B against the closed form.
    auto error = [&](const double dt) {
      const ElasticTensors<dim> tensors = integrate(law, L, end_time, dt);
      double                    largest = 0;
      for (unsigned int i = 0; i < dim; ++i)
        {
          const double l = L[i][i];
          const double a = 1 / (1 - 2 * lambda * l);
          const double A_exact =
            a + (1 - a) * std::exp((2 * l - 1 / lambda) * end_time);
          const double B_exact = std::exp(2 * l * end_time);
          largest =
            std::max({largest,
                      std::abs(tensors.maxwell[i][i] - A_exact) / A_exact,
                      std::abs(tensors.total[i][i] - B_exact) / B_exact});
        }
      return largest;
    };
    const double e1 = error(0.5), e2 = error(0.25), e3 = error(0.125);
    check("  A1, B at t = 20 s with dt = 0.5 s", e1, 2e-3);
    const double order = std::log2(e2 / e3);
    check("  observed order " + rounded(std::round(order * 10) / 10) +
            " is two",
          std::abs(order - 2) < 0.15);
  }



  template <int dim>
  void
  check_shear()
  {
    deallog << "shear start-up, dim = " << dim << std::endl;
    FluidLaw<dim>        law(paper_material());
    const double         lambda = 10, rate = 0.05, end_time = 20;
    const Tensor<2, dim> L = shear<dim>(rate);

    const ElasticTensors<dim> coarse  = integrate(law, L, end_time, 0.5);
    SymmetricTensor<2, dim>   B_exact = unit_symmetric_tensor<dim>();
    const double              gamma   = rate * end_time;
    B_exact[0][1]                     = gamma;
    B_exact[0][0] += gamma * gamma;
    check("  B to round-off",
          (coarse.total - B_exact).norm() / B_exact.norm(),
          1e-13);

    const double decay = std::exp(-end_time / lambda);
    auto         error = [&](const double dt) {
      const ElasticTensors<dim> A   = integrate(law, L, end_time, dt);
      const double              A12 = lambda * rate * (1 - decay);
      const double              A11 = 1 + 2 * lambda * lambda * rate * rate *
                               (1 - decay * (1 + end_time / lambda));
      return std::max(std::abs(A.maxwell[0][1] - A12) / A12,
                      std::abs(A.maxwell[0][0] - A11) / A11);
    };
    const double e1 = error(0.5), e2 = error(0.25), e3 = error(0.125);
    check("  A1 at t = 20 s with dt = 0.5 s", e1, 2e-3);
    const double order = std::log2(e2 / e3);
    check("  observed order " + rounded(std::round(order * 10) / 10) +
            " is two",
          std::abs(order - 2) < 0.15);
  }



  template <int dim>
  void
  check_paper_tensor(const double alpha)
  {
    deallog << "paper's A2, alpha = " << alpha << ", dim = " << dim
            << std::endl;
    const MaterialParameters material = paper_material(alpha);
    const FluidModuli        moduli(material);
    FluidLaw<dim>            law(material);
    const double             lambda = material.relaxation_time;
    const double             beta   = material.beta;
    // Eq. 18: the rate of A2 is (1-a)(1-b)/(1-(1-a)b) (I - A1)/lambda1.
    const double c = (1 - alpha) * (1 - beta) / (1 - (1 - alpha) * beta);
    const Tensor<2, dim> I = unit_symmetric_tensor<dim>();
    const std::function<Tensor<2, dim>(const Tensor<2, dim> &,
                                       const Tensor<2, dim> &)>
      rhs = [&](const Tensor<2, dim> &, const Tensor<2, dim> &A1) {
        return c * (I - A1) / lambda;
      };
    Tensor<2, dim> A1, A2, B;
    runge_kutta<dim>(extension<dim>(0.03), 20, 20000, rhs, lambda, A1, A2, B);
    const ElasticTensors<dim> tensors{symmetrize(A1), symmetrize(B)};
    check("  (1 - k) B + k A1 against eq. 18 integrated",
          (law.paper_tensor(tensors) - symmetrize(A2)).norm() / A2.norm(),
          1e-10);
    // Eq. 17 in the paper's form against the three-element form.
    SymmetricTensor<2, dim> D;
    D[0][1] = 0.01;
    const SymmetricTensor<2, dim> paper_stress =
      2 * moduli.solvent_viscosity * D +
      (1 - (1 - alpha) * beta) * moduli.instantaneous_modulus *
        (law.paper_tensor(tensors) - unit_symmetric_tensor<dim>());
    const SymmetricTensor<2, dim> stress = law.extra_stress(D, tensors);
    check("  eq. 17 equals the three-element stress",
          (stress - paper_stress).norm() / stress.norm(),
          1e-13);
    if (alpha == 0)
      check("  alpha = 0: A2 = A1 (Oldroyd-B)",
            (symmetrize(A2) - symmetrize(A1)).norm() / A1.norm(),
            1e-10);
  }



  template <int dim>
  void
  check_fast_relaxation()
  {
    deallog << "lambda1 = 1e-4 s << dt = 0.5 s, dim = " << dim << std::endl;
    const MaterialParameters material = paper_material(0.2, 1e-4);
    const FluidModuli        moduli(material);
    FluidLaw<dim>            law(material);
    const double             lambda = 1e-4, rate = 0.05, end_time = 5;

    const ElasticTensors<dim> sheared =
      integrate(law, shear<dim>(rate), end_time, 0.5);
    SymmetricTensor<2, dim> D;
    D[0][1]            = rate / 2;
    const double tau12 = law.extra_stress(D, sheared)[0][1];
    const double expected =
      (moduli.solvent_viscosity + moduli.maxwell_modulus * lambda) * rate +
      moduli.equilibrium_modulus * rate * end_time;
    check("  steady shear stress", std::abs(tau12 - expected) / expected, 1e-6);

    const Tensor<2, dim>      L         = extension<dim>(rate);
    const ElasticTensors<dim> stretched = integrate(law, L, end_time, 0.5);
    const double A11 = 1 + 2 * lambda * L[0][0] / (1 - 2 * lambda * L[0][0]);
    // The update takes the rate of M M^T over the step as its chord
    // (M M^T - I)/dt, which keeps A1 positive definite; in this limit that
    // costs a relative error of order dt L_11 = 0.025 in A1 - I.
    check("  steady extension A1_11 - 1, to first order in dt L",
          std::abs(stretched.maxwell[0][0] - A11) / (A11 - 1),
          2 * 0.5 * L[0][0]);
  }



  template <int dim>
  void
  check_predictor()
  {
    deallog << "Stokes predictor, dim = " << dim << std::endl;
    FluidLaw<dim> law(paper_material());
    law.set_time_step(0.5);
    // A deformed, partly relaxed start.
    ElasticTensors<dim> start = ElasticTensors<dim>::identity();
    start.total[0][0]         = 1.6;
    start.total[0][1]         = 0.3;
    start.maxwell[0][0]       = 1.2;
    start.maxwell[1][1]       = 0.9;
    Tensor<2, dim> direction;
    direction[0][0] = 1;
    direction[1][1] = -1;
    direction[0][1] = 0.7;
    direction[1][0] = -0.2;

    const StressPredictor<dim> predictor = law.stress_predictor(start);
    auto                       error     = [&](const double size) {
      const Tensor<2, dim>          L = size * direction;
      const SymmetricTensor<2, dim> D = symmetrize(L);
      const SymmetricTensor<2, dim> full =
        law.extra_stress(D, law.updated_tensors(start, L));
      const Tensor<2, dim>          Q = predictor.elastic_viscosity;
      const SymmetricTensor<2, dim> linear =
        predictor.stress_at_start + symmetrize(Tensor<2, dim>(L * Q)) * 2 +
        2 * law.moduli().solvent_viscosity * D;
      return (full - linear).norm() / full.norm();
    };
    const double e1 = error(1e-3), e2 = error(1e-4);
    check("  error at |dt L| ~ 7e-4", e1, 1e-5);
    check("  error ratio " + rounded(std::round(e1 / e2)) +
            " for a ten times smaller L is 100",
          std::abs(e1 / e2 - 100) < 5);
  }



  template <int dim>
  void
  check_positivity()
  {
    deallog << "positive definiteness, dim = " << dim << std::endl;
    FluidLaw<dim> law(paper_material());
    law.set_time_step(0.5);
    Tensor<2, dim> L;
    L[0][0] = 1.5;
    L[1][1] = -1.5;
    L[0][1] = 1;
    L[1][0] = -0.75;
    check("  dt L of size 1 is admissible", law.admissible(L));
    ElasticTensors<dim> tensors = ElasticTensors<dim>::identity();
    double              lowest  = 1;
    for (unsigned int n = 0; n < 5; ++n)
      {
        tensors = law.updated_tensors(tensors, L);
        lowest  = std::min({lowest,
                            smallest_eigenvalue(tensors.maxwell),
                            smallest_eigenvalue(tensors.total)});
      }
    check("  A1 and B stay positive definite over 5 steps", lowest > 0);
    check("  det B stays 1 (incompressible, 2D exact)",
          dim == 3 || std::abs(determinant(tensors.total) - 1) < 1e-9);
    Tensor<2, dim> too_fast;
    too_fast[0][0] = 5; // dt L / 2 = 1.25: I - dt L/2 reverses orientation
    check("  dt L_11 = 2.5 is not admissible", !law.admissible(too_fast));
  }
} // namespace



int
main()
{
  std::ofstream logfile("output");
  deallog.attach(logfile, /*print_job_id=*/false);
  deallog.depth_console(0);

  const FluidModuli moduli(paper_material());
  check("G0 = 3000 Pa", std::abs(moduli.instantaneous_modulus - 3000), 1e-9);
  check("G_inf = 600 Pa", std::abs(moduli.equilibrium_modulus - 600), 1e-9);
  check("G_m = 1920 Pa", std::abs(moduli.maxwell_modulus - 1920), 1e-9);
  check("eta_s = 4800 Pa s", std::abs(moduli.solvent_viscosity - 4800), 1e-9);

  check_extension<2>();
  check_extension<3>();
  check_shear<2>();
  check_shear<3>();
  check_paper_tensor<2>(0.2);
  check_paper_tensor<3>(0.2);
  check_paper_tensor<3>(0.);
  check_fast_relaxation<2>();
  check_fast_relaxation<3>();
  check_predictor<2>();
  check_predictor<3>();
  check_positivity<2>();
  check_positivity<3>();
}
