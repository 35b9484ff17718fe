// Checks the remodelling time lambda_r of Spheroid::Fluid::FluidLaw<dim>
// (upper-convected derivative of B = (I - B)/lambda_r, doc/fluid-model.md)
// for the paper's material (E0 = 9 kPa, alpha = 0.2, beta = 0.2,
// lambda1 = 10 s) against closed forms:
//  - at rest (L = 0) B - I decays as exp(-t/lambda_r) and A1 - I as
//    exp(-t/lambda1), over 200 and 2000 steps of 0.5 s (lambda_r = 100 s),
//    to round-off of the size at the start;
//  - extension at a constant rate (3D uniaxial L = e diag(1, -1/2, -1/2),
//    2D planar L = e diag(1, -1)) for 20 s, then rest for 40 s:
//    B_ii = b + (1 - b) exp((2 L_ii - 1/lambda_r) t), b = 1/(1 - 2 lambda_r
//    L_ii), then B_ii - 1 decaying with exp(-t/lambda_r); the error at
//    dt = 0.5 s and its order under halving dt (second order expected);
//  - lambda_r infinite (the default) gives B_new = M B M^T and the paper's
//    predictor bit for bit; lambda_r = 1e12 s differs from it by dt/lambda_r;
//  - the Stokes predictor against the full update, error shrinking as
//    |dt L|^2 with lambda_r = 5 s, and the predictor that ignores the
//    remodelling failing that test;
//  - Verification::HomogeneousCompression::for_fluid with lambda_r = 20 s
//    (a cylinder, H0 = 200 um, A0 = pi (100 um)^2, 5e-5 strain at 36 s)
//    against the linear closed form F = 3 A0 [G_inf lambda_r r
//    (1 - e^-t/lambda_r) + G_m lambda1 r (1 - e^-t/lambda1) + eta_s r] in
//    compression and its relaxation in the hold (each branch decaying with
//    its own time);
//  - the entry: "inf" by default, a positive number read, and 0, -5, nan,
//    "soon" rejected with an error naming Material/Remodelling time.

#include <deal.II/base/logstream.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <spheroid/core/material_parameters.h>
#include <spheroid/fluid/fluid_law.h>
#include <spheroid/loading/loading_schedule.h>
#include <spheroid/verification/homogeneous_compression.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <string>

#include "check_tools.h"
#include "fluid_law_cases.h"

using namespace dealii;
using UnitTest::check;
using UnitTest::extension;
using UnitTest::rounded;
using namespace Spheroid;
using namespace Spheroid::Fluid;

namespace
{
  MaterialParameters
  material(const double remodelling_time)
  {
    return UnitTest::paper_material(0.2, 10, remodelling_time);
  }

  /// A deformed, partly relaxed state.
  template <int dim>
  ElasticTensors<dim>
  deformed()
  {
    ElasticTensors<dim> start = ElasticTensors<dim>::identity();
    start.total[0][0]         = 1.6;
    start.total[0][1]         = 0.3;
    start.total[1][1]         = 0.8;
    start.maxwell[0][0]       = 1.2;
    start.maxwell[1][1]       = 0.9;
    start.maxwell[0][1]       = -0.1;
    return start;
  }

  template <int dim>
  Tensor<2, dim>
  general_gradient(const double size)
  {
    Tensor<2, dim> L;
    L[0][0] = size;
    L[1][1] = -size;
    L[0][1] = 0.7 * size;
    L[1][0] = -0.2 * size;
    return L;
  }



  template <int dim>
  void
  check_rest()
  {
    deallog << "rest, dim = " << dim << std::endl;
    const double  lambda_r = 100, lambda1 = 10, dt = 0.5;
    FluidLaw<dim> law(material(lambda_r));
    law.set_time_step(dt);
    const ElasticTensors<dim>     start   = deformed<dim>();
    const SymmetricTensor<2, dim> I       = unit_symmetric_tensor<dim>();
    ElasticTensors<dim>           tensors = start;
    double                        B_error = 0, A_error = 0;
    unsigned int                  n = 0;
    for (const unsigned int n_end : {200u, 2000u})
      {
        for (; n < n_end; ++n)
          tensors = law.updated_tensors(tensors, Tensor<2, dim>());
        const double t = n * dt;
        // Against the exact decay, relative to the size at the start.
        B_error = std::max(B_error,
                           (tensors.total - I -
                            std::exp(-t / lambda_r) * (start.total - I))
                               .norm() /
                             (start.total - I).norm());
        A_error = std::max(A_error,
                           (tensors.maxwell - I -
                            std::exp(-t / lambda1) * (start.maxwell - I))
                               .norm() /
                             (start.maxwell - I).norm());
      }
    check("  B - I at t = 100 s and 1000 s (e^-1, e^-10)", B_error, 1e-13);
    check("  A1 - I at t = 100 s and 1000 s", A_error, 1e-13);
  }



  template <int dim>
  void
  check_extension_then_rest()
  {
    deallog << "extension for 20 s, then rest for 40 s, dim = " << dim
            << std::endl;
    const double         lambda_r = 30, rate = 0.03;
    const double         stretch_time = 20, rest_time = 40;
    FluidLaw<dim>        law(material(lambda_r));
    const Tensor<2, dim> L = extension<dim>(rate);

    // Relative error of the diagonal of B - I at the end of the stretch and
    // of the rest; B stays diagonal.
    auto error = [&](const double dt) {
      law.set_time_step(dt);
      ElasticTensors<dim> tensors = ElasticTensors<dim>::identity();
      for (unsigned int n = 0; n < std::lround(stretch_time / dt); ++n)
        tensors = law.updated_tensors(tensors, L);
      const ElasticTensors<dim> stretched = tensors;
      for (unsigned int n = 0; n < std::lround(rest_time / dt); ++n)
        tensors = law.updated_tensors(tensors, Tensor<2, dim>());
      double largest = 0;
      for (unsigned int i = 0; i < dim; ++i)
        {
          const double l = L[i][i];
          const double b = 1 / (1 - 2 * lambda_r * l);
          const double B_stretched =
            b + (1 - b) * std::exp((2 * l - 1 / lambda_r) * stretch_time);
          const double B_rested =
            1 + (B_stretched - 1) * std::exp(-rest_time / lambda_r);
          largest = std::max({largest,
                              std::abs(stretched.total[i][i] - B_stretched) /
                                std::abs(B_stretched - 1),
                              std::abs(tensors.total[i][i] - B_rested) /
                                std::abs(B_rested - 1)});
        }
      return largest;
    };
    const double e1 = error(0.5), e2 = error(0.25), e3 = error(0.125);
    check("  B - I after stretch and rest with dt = 0.5 s", e1, 2e-3);
    const double order = std::log2(e2 / e3);
    check("  observed order " + rounded(std::round(order * 10) / 10) +
            " is two",
          std::abs(order - 2) < 0.15);
  }



  template <int dim>
  void
  check_infinite()
  {
    deallog << "lambda_r infinite, dim = " << dim << std::endl;
    const double  infinite = std::numeric_limits<double>::infinity();
    FluidLaw<dim> law(material(infinite));
    check("  the default is infinite",
          std::isinf(MaterialParameters().remodelling_time));
    law.set_time_step(0.5);
    const ElasticTensors<dim> start = deformed<dim>();
    const Tensor<2, dim>      L     = general_gradient<dim>(0.3);

    // The paper's update and predictor, written out here.
    const Tensor<2, dim>          M       = law.step_deformation(L);
    const SymmetricTensor<2, dim> B_paper = symmetrize(
      Tensor<2, dim>(M * Tensor<2, dim>(start.total) * transpose(M)));
    const ElasticTensors<dim> updated = law.updated_tensors(start, L);
    check("  B_new = M B M^T bit for bit", updated.total == B_paper);

    const FluidModuli            &moduli = law.moduli();
    const ExponentialWeights      w      = exponential_weights(0.5, 10);
    const SymmetricTensor<2, dim> I      = unit_symmetric_tensor<dim>();
    const SymmetricTensor<2, dim> start_paper =
      moduli.equilibrium_modulus * (start.total - I) +
      moduli.maxwell_modulus * w.decay * (start.maxwell - I);
    const SymmetricTensor<2, dim> Q_paper =
      0.5 *
      (moduli.equilibrium_modulus * start.total +
       moduli.maxwell_modulus * (w.decay * start.maxwell + w.weight_old * I));
    const StressPredictor<dim> predictor = law.stress_predictor(start);
    check("  the predictor's tau_start and Q bit for bit",
          predictor.stress_at_start == start_paper &&
            predictor.elastic_viscosity == Q_paper);

    FluidLaw<dim> slow(material(1e12));
    slow.set_time_step(0.5);
    const double gap =
      (slow.updated_tensors(start, L).total - updated.total).norm() /
      (updated.total - I).norm();
    check("  lambda_r = 1e12 s: B within 2 dt/lambda_r", gap, 2 * 0.5 / 1e12);
  }



  template <int dim>
  void
  check_predictor()
  {
    deallog << "Stokes predictor, lambda_r = 5 s, dim = " << dim << std::endl;
    FluidLaw<dim> law(material(5));
    FluidLaw<dim> paper(material(std::numeric_limits<double>::infinity()));
    law.set_time_step(0.5);
    paper.set_time_step(0.5);
    const ElasticTensors<dim> start = deformed<dim>();

    auto error = [&](const StressPredictor<dim> &predictor, const double size) {
      const Tensor<2, dim>          L = general_gradient<dim>(size);
      const SymmetricTensor<2, dim> D = symmetrize(L);
      const SymmetricTensor<2, dim> full =
        law.extra_stress(D, law.updated_tensors(start, L));
      const Tensor<2, dim>          Q = predictor.elastic_viscosity;
      const SymmetricTensor<2, dim> linear =
        predictor.stress_at_start + symmetrize(Tensor<2, dim>(L * Q)) * 2 +
        2 * law.moduli().solvent_viscosity * D;
      return (full - linear).norm() / full.norm();
    };
    const StressPredictor<dim> predictor = law.stress_predictor(start);
    const double e1 = error(predictor, 1e-3), e2 = error(predictor, 1e-4);
    check("  error at |dt L| ~ 7e-4", e1, 1e-5);
    check("  error ratio " + rounded(std::round(e1 / e2)) +
            " for a ten times smaller L is 100",
          std::abs(e1 / e2 - 100) < 5);
    const double ignoring = error(paper.stress_predictor(start), 1e-3);
    check("  the predictor without remodelling is off by more than 1e-3",
          ignoring > 1e-3,
          "error " + rounded(ignoring));
  }



  void
  check_homogeneous_compression()
  {
    deallog << "homogeneous compression, small strain, lambda_r = 20 s"
            << std::endl;
    const double             H0 = 200e-6, A0 = M_PI * 100e-6 * 100e-6;
    const double             speed = 3e-10, rate = speed / H0, tc = 36;
    const double             lambda1 = 10, lambda_r = 20;
    const double             G0 = 3000, G_inf = 600, G_m = 0.8 * 0.8 * G0;
    const double             eta_s = 0.8 * 0.2 * lambda1 * G0;
    Loading::LoadingSchedule schedule;
    schedule.plate_speed = speed;
    schedule.release     = Loading::Release::slow;
    std::vector<double> times;
    for (double x = 2; x <= 96 + 1e-9; x += 2)
      times.push_back(x);
    const auto states = Verification::HomogeneousCompression::for_fluid(
                          material(lambda_r), schedule, false, H0, A0)
                          .solve(times);
    // The part of a branch (modulus G, time lambda) in the force over 3 A0.
    auto branch = [&](const double G, const double lambda, const double t) {
      return t <= tc ? G * lambda * rate * (1 - std::exp(-t / lambda)) :
                       G * lambda * rate * (1 - std::exp(-tc / lambda)) *
                         std::exp(-(t - tc) / lambda);
    };
    double worst = 0;
    for (const Verification::HomogeneousState &state : states)
      {
        const double linear = 3 * A0 *
                              (branch(G_inf, lambda_r, state.time) +
                               branch(G_m, lambda1, state.time) +
                               (state.time <= tc ? eta_s * rate : 0));
        worst = std::max(worst, std::abs(state.force - linear) / linear);
      }
    check("  force against the linear closed form", worst, 2e-4);
  }



  /// The error message of parsing @p value, empty if it parses.
  std::string
  parse_error(const std::string &value, double &remodelling_time)
  {
    ParameterHandler prm;
    MaterialParameters::declare_parameters(prm);
    if (!value.empty())
      {
        prm.enter_subsection("Material");
        prm.set("Remodelling time", value);
        prm.leave_subsection();
      }
    MaterialParameters m;
    try
      {
        m.parse_parameters(prm);
      }
    catch (const std::exception &error)
      {
        return error.what();
      }
    remodelling_time = m.remodelling_time;
    return "";
  }



  void
  check_entry()
  {
    deallog << "Material/Remodelling time" << std::endl;
    double value = 0;
    check("  default: parses, infinite",
          parse_error("", value).empty() && std::isinf(value) && value > 0);
    check("  3600 reads 3600",
          parse_error("3600", value).empty() && value == 3600);
    for (const std::string bad : {"0", "-5", "nan", "soon"})
      {
        const std::string message = parse_error(bad, value);
        check("  '" + bad + "' is an error naming the entry",
              message.find("Material/Remodelling time") != std::string::npos,
              message.empty() ? "accepted" : message);
      }
  }
} // namespace



int
main()
{
  std::ofstream logfile("output");
  deallog.attach(logfile, /*print_job_id=*/false);
  deallog.depth_console(0);

  check_rest<2>();
  check_rest<3>();
  check_extension_then_rest<2>();
  check_extension_then_rest<3>();
  check_infinite<2>();
  check_infinite<3>();
  check_predictor<2>();
  check_predictor<3>();
  check_homogeneous_compression();
  check_entry();
}
