// Checks Spheroid::Solid::exponential_weights and ViscoelasticLaw<dim>
// (dim = 2, 3; E0 = 9 kPa, nu = 0.5, so G0 = 3 kPa; one branch with
// alpha = 0.2, tau = 10 s, and the Prony series 0.5:1 s, 0.3:10 s, both with
// G_inf = 0.2 G0) against references computed independently here:
//  - the weights against composite Gauss quadrature of their defining
//    integrals h int_0^1 e^{-h(1-s)} (1-s) ds and h int_0^1 e^{-h(1-s)} s ds,
//    their sum with the decay against 1 (H = C^-1 = const is an exact
//    solution), continuity at h = 1e-3 where a series takes over, and the
//    limits h -> 0 (both weights h/2) and h -> infinity (weight_new -> 1);
//  - the stress from rest (H = C^-1 = I) for dt << tau against the
//    neo-Hookean G0 (B - I), for dt >> tau against G_inf (B - I), and in
//    between against mu_eff (B - I), mu_eff = G_inf + sum G_i (1 - e^-h)/h;
//  - the spatial tangent c against central finite differences of tau(F) at
//    a general F, p != 0 and a relaxed state, through the Lie derivative
//    relation D tau[dF] = c : sym(l) + l tau + tau l^T, l = dF F^-1;
//  - add_tangent_block, the assembly's form of the tangent, against the
//    contraction sym(G_I) : c : sym(G_K) + tr(G_I^T G_K tau) with the test
//    gradients G = e_a (x) g (and, axisymmetric, + h e_th (x) e_th for
//    a = 0) written out here, for meshes of dimension 2 (planar and
//    axisymmetric) and 3;
//  - updated_state against classical RK4 (1e5 substeps) for
//    dH/dt = (C^-1(t) - H)/tau with C^-1 linear in time over the step, for
//    dt = 10 s x {1e-3, 0.5, 50} (dt/tau = that for tau = 10 s, ten times
//    that for tau = 1 s);
//  - the volumetric constraint (J - 1) + p / kappa, kappa = Lame's lambda.

#include <deal.II/base/logstream.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <spheroid/core/material_parameters.h>
#include <spheroid/solid/viscoelastic_law.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <vector>

#include "check_tools.h"

using namespace dealii;
using UnitTest::check;
using UnitTest::rounded;
using namespace Spheroid;
using namespace Spheroid::Solid;

namespace
{


  double
  relative_error(const double value, const double reference)
  {
    return std::abs(value - reference) / std::abs(reference);
  }

  template <int rank, int dim>
  double
  relative_error(const SymmetricTensor<rank, dim> &value,
                 const SymmetricTensor<rank, dim> &reference)
  {
    return (value - reference).norm() / reference.norm();
  }

  // The moduli written out by hand: G0 = 9e3 / (2 (1 + 0.5)) = 3000 Pa.
  const double G0    = 3000;
  const double G_inf = 0.2 * G0;

  struct Material
  {
    std::string                            name;
    MaterialParameters                     parameters;
    std::vector<std::pair<double, double>> branches; // (G_i, tau_i)
  };

  std::vector<Material>
  materials()
  {
    MaterialParameters one;
    one.youngs_modulus       = 9e3;
    one.poissons_ratio       = 0.5;
    one.alpha                = 0.2;
    one.relaxation_time      = 10;
    MaterialParameters prony = one;
    prony.prony_series       = {{0.5, 1.0}, {0.3, 10.0}};
    return {{"one branch", one, {{0.8 * G0, 10.}}},
            {"Prony series", prony, {{0.5 * G0, 1.}, {0.3 * G0, 10.}}}};
  }

  template <int dim>
  Tensor<2, dim>
  top_left(const std::array<std::array<double, 3>, 3> &a)
  {
    Tensor<2, dim> t;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = 0; j < dim; ++j)
        t[i][j] = a[i][j];
    return t;
  }

  // Incompressible uniaxial stretch l along the last axis.
  template <int dim>
  Tensor<2, dim>
  uniaxial(const double l)
  {
    Tensor<2, dim> F;
    for (unsigned int d = 0; d < dim - 1; ++d)
      F[d][d] = std::pow(l, -1. / (dim - 1));
    F[dim - 1][dim - 1] = l;
    return F;
  }

  // A general deformation with shear (not symmetric, det > 0).
  template <int dim>
  Tensor<2, dim>
  general_deformation()
  {
    return top_left<dim>(
      {{{{1.10, 0.30, -0.05}}, {{-0.12, 0.92, 0.20}}, {{0.15, -0.07, 1.04}}}});
  }

  // Another one, to build a state away from H = I.
  template <int dim>
  Tensor<2, dim>
  earlier_deformation()
  {
    return top_left<dim>(
      {{{{0.95, 0.10, 0.00}}, {{0.05, 1.02, -0.08}}, {{0.00, 0.12, 0.98}}}});
  }

  // B - I = F F^T - I, written out by components.
  template <int dim>
  SymmetricTensor<2, dim>
  b_minus_identity(const Tensor<2, dim> &F)
  {
    SymmetricTensor<2, dim> b;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = i; j < dim; ++j)
        {
          for (unsigned int k = 0; k < dim; ++k)
            b[i][j] += F[i][k] * F[j][k];
          if (i == j)
            b[i][j] -= 1;
        }
    return b;
  }

  // C^-1 = F^-1 F^-T.
  template <int dim>
  SymmetricTensor<2, dim>
  inverse_right_cauchy_green(const Tensor<2, dim> &F)
  {
    const Tensor<2, dim> F_inv = invert(F);
    return symmetrize(F_inv * transpose(F_inv));
  }



  void
  test_weights()
  {
    deallog << "exponential weights" << std::endl;
    // Composite 10-point Gauss rule on 1000 cells of [0, 1]: exact to
    // round-off for h <= 1e3, since e^{-h(1-s)} varies by at most a factor e
    // per cell.
    const QGauss<1> gauss(10);
    const auto      reference = [&](const double h) {
      const unsigned int n_cells  = 1000;
      double             old_part = 0, new_part = 0;
      for (unsigned int c = 0; c < n_cells; ++c)
        for (unsigned int q = 0; q < gauss.size(); ++q)
          {
            const double s = (c + gauss.point(q)[0]) / n_cells;
            const double w = gauss.weight(q) / n_cells * std::exp(-h * (1 - s));
            old_part += w * (1 - s);
            new_part += w * s;
          }
      return std::make_pair(h * old_part, h * new_part);
    };

    // The series h/2 - h^2/3 + h^3/8 used below h = 1e-3 for weight_old
    // leaves out -h^4/30, a relative error of h^3/15 (up to 6.7e-11); the
    // closed form above it only loses digits to cancellation.
    double sum_error = 0, series_error = 0, closed_form_error = 0;
    for (const double h :
         {1e-10, 1e-6, 5e-4, 9.99e-4, 1e-3, 1.001e-3, 1e-2, 0.5, 1., 10., 1e3})
      for (const double tau : {1., 10.})
        {
          const ExponentialWeights w    = exponential_weights(h * tau, tau);
          const auto [old_ref, new_ref] = reference(h);
          sum_error =
            std::max(sum_error,
                     std::abs(w.decay + w.weight_old + w.weight_new - 1));
          double &error =
            ((h * tau) / tau < 1e-3 ? series_error : closed_form_error);
          error = std::max({error,
                            relative_error(w.decay, std::exp(-h)),
                            relative_error(w.weight_old, old_ref),
                            relative_error(w.weight_new, new_ref)});
        }
    check("  decay + weight_old + weight_new = 1", sum_error, 1e-14);
    check("  weights match quadrature of their integrals, h < 1e-3 (rel.)",
          series_error,
          1e-10);
    check("  weights match quadrature of their integrals, h >= 1e-3 (rel.)",
          closed_form_error,
          1e-11);

    // Across the switch from the series to the closed form:
    const ExponentialWeights below =
      exponential_weights(std::nextafter(1e-3, 0.), 1.);
    const ExponentialWeights at = exponential_weights(1e-3, 1.);
    check("  weights continuous at h = 1e-3 (rel. jump)",
          std::max(relative_error(below.weight_old, at.weight_old),
                   relative_error(below.weight_new, at.weight_new)),
          1e-9);

    const double             h_small = 1e-10;
    const ExponentialWeights small   = exponential_weights(h_small, 1.);
    check("  h -> 0: both weights h/2, decay 1 (rel.)",
          std::max({relative_error(small.weight_old, h_small / 2),
                    relative_error(small.weight_new, h_small / 2),
                    std::abs(small.decay - 1)}),
          1e-9);
    const ExponentialWeights large = exponential_weights(1e13, 10.);
    check("  h -> infinity: weight_new 1, weight_old and decay 0",
          std::max({std::abs(large.weight_new - 1),
                    std::abs(large.weight_old),
                    std::abs(large.decay)}),
          1e-10);

    const ExponentialWeights half = exponential_weights(5., 10.);
    deallog << "  h = 0.5: decay " << rounded(half.decay) << ", weight_old "
            << rounded(half.weight_old) << ", weight_new "
            << rounded(half.weight_new) << std::endl;
  }



  template <int dim>
  void
  test_stress_limits(const Material &material)
  {
    deallog << dim << "D, " << material.name << ": stress from rest"
            << std::endl;
    ViscoelasticLaw<dim>         law(material.parameters);
    const ViscoelasticState<dim> rest = law.initial_state();

    double tau_min = std::numeric_limits<double>::max(), tau_max = 0;
    for (const auto &[G, tau] : material.branches)
      {
        tau_min = std::min(tau_min, tau);
        tau_max = std::max(tau_max, tau);
      }

    double instantaneous_error = 0, equilibrium_error = 0, between_error = 0;
    for (const Tensor<2, dim> &F :
         {uniaxial<dim>(0.8), general_deformation<dim>()})
      {
        const SymmetricTensor<2, dim> b = b_minus_identity(F);

        law.set_time_step(1e-10 * tau_min);
        const SymmetricTensor<2, dim> instantaneous =
          law.kirchhoff_stress_without_pressure(F, rest);
        instantaneous_error =
          std::max(instantaneous_error, relative_error(instantaneous, G0 * b));

        law.set_time_step(1e11 * tau_max);
        const SymmetricTensor<2, dim> relaxed =
          law.kirchhoff_stress_without_pressure(F, rest);
        equilibrium_error =
          std::max(equilibrium_error, relative_error(relaxed, G_inf * b));

        if (F == uniaxial<dim>(0.8))
          deallog << "  uniaxial stretch 0.8: tau_11, tau_" << dim << dim
                  << " [Pa]: dt << tau " << rounded(instantaneous[0][0]) << " "
                  << rounded(instantaneous[dim - 1][dim - 1]) << ", dt >> tau "
                  << rounded(relaxed[0][0]) << " "
                  << rounded(relaxed[dim - 1][dim - 1]) << std::endl;

        // A step of 10 s from rest: each branch keeps (1 - e^-h)/h of G_i.
        law.set_time_step(10.);
        double mu_eff = G_inf;
        for (const auto &[G, tau] : material.branches)
          mu_eff += G * (1 - std::exp(-10. / tau)) / (10. / tau);
        between_error = std::max(
          {between_error,
           relative_error(law.kirchhoff_stress_without_pressure(F, rest),
                          mu_eff * b),
           relative_error(law.tangent_shear_modulus(), mu_eff)});
        if (F == uniaxial<dim>(0.8))
          deallog << "  dt = 10: mu_eff [Pa] " << rounded(mu_eff) << std::endl;
      }
    check("  dt << tau: tau = G0 (B - I) (rel.)", instantaneous_error, 1e-9);
    check("  dt >> tau: tau = G_inf (B - I) (rel.)", equilibrium_error, 1e-9);
    check("  dt = 10: tau = mu_eff (B - I), tangent modulus mu_eff (rel.)",
          between_error,
          1e-12);
  }



  template <int dim>
  void
  test_tangent(const Material &material)
  {
    deallog << dim << "D, " << material.name << ": spatial tangent"
            << std::endl;
    ViscoelasticLaw<dim> law(material.parameters);
    // A state after a 3 s step to another deformation, then a 0.7 s step.
    law.set_time_step(3.);
    const ViscoelasticState<dim> state =
      law.updated_state(earlier_deformation<dim>(), law.initial_state());
    law.set_time_step(0.7);

    const Tensor<2, dim>          F     = general_deformation<dim>();
    const double                  p     = 800;
    const SymmetricTensor<2, dim> tau   = law.kirchhoff_stress(F, p, state);
    const Tensor<2, dim>          tau_t = tau;
    const SymmetricTensor<4, dim> c     = law.spatial_tangent(F, p);

    Tensor<2, dim> simple_shear;
    simple_shear[0][1] = 1;

    // A general direction, a simple shear and a dilation.
    const std::vector<Tensor<2, dim>> directions = {
      top_left<dim>(
        {{{{0.3, -0.5, 0.2}}, {{0.7, 0.1, -0.4}}, {{-0.2, 0.6, 0.5}}}}),
      simple_shear,
      Tensor<2, dim>(unit_symmetric_tensor<dim>())};

    double       error   = 0;
    const double epsilon = 1e-6;
    for (const Tensor<2, dim> &dF : directions)
      {
        const SymmetricTensor<2, dim> difference =
          (law.kirchhoff_stress(F + epsilon * dF, p, state) -
           law.kirchhoff_stress(F - epsilon * dF, p, state)) /
          (2 * epsilon);
        const Tensor<2, dim>          l = dF * invert(F);
        const SymmetricTensor<2, dim> predicted =
          c * symmetrize(l) + symmetrize(l * tau_t + tau_t * transpose(l));
        error = std::max(error, relative_error(difference, predicted));
      }
    check("  tangent matches finite differences (rel.)", error, 1e-6);
    deallog << "  tau_11, tau_12 [Pa]: " << rounded(tau[0][0]) << " "
            << rounded(tau[0][1])
            << ", mu_eff [Pa]: " << rounded(law.tangent_shear_modulus())
            << std::endl;
  }



  /// The test gradient of N e_a in 3D: e_a (x) g, plus h e_th (x) e_th
  /// for a = 0 (axisymmetric; e_th is the third direction).
  template <int mesh_dim>
  Tensor<2, 3>
  test_gradient(const unsigned int         a,
                const Tensor<1, mesh_dim> &g,
                const double               h)
  {
    Tensor<2, 3> G;
    for (unsigned int j = 0; j < mesh_dim; ++j)
      G[a][j] = g[j];
    if (a == 0)
      G[2][2] += h;
    return G;
  }

  template <int mesh_dim>
  void
  test_tangent_block(const Material &material, const bool axisymmetric)
  {
    deallog << mesh_dim << "D mesh"
            << (axisymmetric ? " (axisymmetric), " : ", ") << material.name
            << ": tangent block" << std::endl;
    ViscoelasticLaw<3> law(material.parameters);
    law.set_time_step(0.7);
    const Tensor<2, 3>          F  = general_deformation<3>();
    const double                p  = 800;
    const double                pJ = p * determinant(F);
    const SymmetricTensor<2, 3> tau =
      law.kirchhoff_stress(F, p, law.initial_state());
    const SymmetricTensor<4, 3> c = law.spatial_tangent(F, p);

    Tensor<1, mesh_dim> gI, gK, tau_gI;
    for (unsigned int d = 0; d < mesh_dim; ++d)
      {
        gI[d] = 0.3 + 0.7 * d;
        gK[d] = -0.5 + 0.4 * d * d;
      }
    for (unsigned int d = 0; d < mesh_dim; ++d)
      for (unsigned int e = 0; e < mesh_dim; ++e)
        tau_gI[d] += tau[d][e] * gI[e];
    const double hI  = axisymmetric ? 0.8 : 0;
    const double hK  = axisymmetric ? -0.35 : 0;
    const double JxW = 1.7;

    Tensor<2, mesh_dim> block;
    law.add_tangent_block(gI, tau_gI, hI, gK, hK, pJ, tau[2][2], JxW, block);
    double largest = 0, error = 0;
    for (unsigned int a = 0; a < mesh_dim; ++a)
      for (unsigned int b = 0; b < mesh_dim; ++b)
        {
          const Tensor<2, 3> GI = test_gradient(a, gI, hI);
          const Tensor<2, 3> GK = test_gradient(b, gK, hK);
          const double       reference =
            (symmetrize(GI) * c * symmetrize(GK) +
             trace(transpose(GI) * GK * Tensor<2, 3>(tau))) *
            JxW;
          largest = std::max(largest, std::abs(reference));
          error   = std::max(error, std::abs(block[a][b] - reference));
        }
    check("  block = contraction with spatial_tangent (rel.)",
          error / largest,
          1e-13);
  }



  // Classical RK4 for dH/dt = (C^-1(t) - H)/tau, C^-1 linear from C0 to C1.
  template <int dim>
  SymmetricTensor<2, dim>
  integrate_rk4(const SymmetricTensor<2, dim> &H_start,
                const SymmetricTensor<2, dim> &C0,
                const SymmetricTensor<2, dim> &C1,
                const double                   dt,
                const double                   tau,
                const unsigned int             n_steps)
  {
    const double k   = dt / n_steps;
    const auto   rhs = [&](const double t, const SymmetricTensor<2, dim> &H) {
      return ((C0 + (t / dt) * (C1 - C0)) - H) / tau;
    };
    SymmetricTensor<2, dim> H = H_start;
    for (unsigned int n = 0; n < n_steps; ++n)
      {
        const double                  t  = n * k;
        const SymmetricTensor<2, dim> k1 = rhs(t, H);
        const SymmetricTensor<2, dim> k2 = rhs(t + k / 2, H + (k / 2) * k1);
        const SymmetricTensor<2, dim> k3 = rhs(t + k / 2, H + (k / 2) * k2);
        const SymmetricTensor<2, dim> k4 = rhs(t + k, H + k * k3);
        H += (k / 6) * (k1 + 2 * k2 + 2 * k3 + k4);
      }
    return H;
  }



  template <int dim>
  void
  test_history(const Material &material)
  {
    deallog << dim << "D, " << material.name << ": history update" << std::endl;
    ViscoelasticLaw<dim> law(material.parameters);
    const Tensor<2, dim> F_old = earlier_deformation<dim>();
    const Tensor<2, dim> F_new = general_deformation<dim>();

    // The state at the start of the step: after a first step of 3 s from
    // rest, which is itself checked against RK4.
    law.set_time_step(3.);
    const ViscoelasticState<dim>  rest      = law.initial_state();
    const ViscoelasticState<dim>  state_old = law.updated_state(F_old, rest);
    const SymmetricTensor<2, dim> C_old     = inverse_right_cauchy_green(F_old);
    const SymmetricTensor<2, dim> C_new     = inverse_right_cauchy_green(F_new);
    double                        error     = 0;
    for (unsigned int i = 0; i < material.branches.size(); ++i)
      error =
        std::max(error,
                 relative_error(state_old.internal_tensors[i],
                                integrate_rk4(unit_symmetric_tensor<dim>(),
                                              unit_symmetric_tensor<dim>(),
                                              C_old,
                                              3.,
                                              material.branches[i].second,
                                              100000)));
    error =
      std::max(error,
               relative_error(state_old.inverse_right_cauchy_green, C_old));
    check("  first step of 3 s from rest matches RK4 (rel.)", error, 1e-9);

    for (const double ratio : {1e-3, 0.5, 50.})
      {
        const double dt = 10 * ratio;
        law.set_time_step(dt);
        const ViscoelasticState<dim> state_new =
          law.updated_state(F_new, state_old);
        double step_error =
          relative_error(state_new.inverse_right_cauchy_green, C_new);
        for (unsigned int i = 0; i < material.branches.size(); ++i)
          step_error =
            std::max(step_error,
                     relative_error(state_new.internal_tensors[i],
                                    integrate_rk4(state_old.internal_tensors[i],
                                                  C_old,
                                                  C_new,
                                                  dt,
                                                  material.branches[i].second,
                                                  100000)));
        check("  dt = " + rounded(dt) + ": H matches RK4 (rel.)",
              step_error,
              1e-9);
        deallog << "    H_11, H_12 of the last branch: "
                << rounded(state_new.internal_tensors.back()[0][0]) << " "
                << rounded(state_new.internal_tensors.back()[0][1])
                << std::endl;
      }
  }



  void
  test_volumetric()
  {
    deallog << "volumetric constraint" << std::endl;
    MaterialParameters material;
    material.youngs_modulus = 9e3;
    material.poissons_ratio = 0.5;
    check("  nu = 0.5: 1/kappa = 0 [1/Pa]",
          std::abs(ViscoelasticLaw<3>(material).inverse_volumetric_modulus),
          1e-20);
    // kappa = 9e3 * 0.3 / (1.3 * 0.4) = 5192.31 Pa.
    material.poissons_ratio = 0.3;
    const ViscoelasticLaw<3> law(material);
    const double             kappa = 9e3 * 0.3 / (1.3 * 0.4);
    check("  nu = 0.3: g(J, p) = (J - 1) + p / kappa (rel.)",
          relative_error(law.pressure_constraint(1.01, 100.),
                         0.01 + 100. / kappa),
          1e-12);
    deallog << "  g(1.01, 100 Pa) = "
            << rounded(law.pressure_constraint(1.01, 100.)) << std::endl;
  }
} // namespace



int
main()
{
  std::ofstream logfile("output");
  deallog.attach(logfile, /*print_job_id=*/false);
  deallog.depth_console(0);

  test_weights();
  for (const Material &material : materials())
    {
      test_stress_limits<2>(material);
      test_stress_limits<3>(material);
      test_tangent<2>(material);
      test_tangent<3>(material);
      test_tangent_block<2>(material, false);
      test_tangent_block<2>(material, true);
      test_tangent_block<3>(material, false);
      test_history<2>(material);
      test_history<3>(material);
    }
  test_volumetric();
}
