#include <deal.II/base/utilities.h>

#include <spheroid/core/material_parameters.h>

namespace Spheroid
{
  namespace
  {
    /// A positive number of seconds or inf: Patterns::Double does not read
    /// "inf", so the entry is Patterns::Anything and is checked here.
    double
    parse_remodelling_time(const std::string &text)
    {
      const std::string value = dealii::Utilities::trim(text);
      const std::string error =
        "Material/Remodelling time must be a positive time [s] or inf, not '" +
        value + "'.";
      double time = 0;
      try
        {
          time = dealii::Utilities::string_to_double(value);
        }
      catch (...)
        {
          AssertThrow(false, dealii::ExcMessage(error));
        }
      // Also rejects nan, which string_to_double reads.
      AssertThrow(time > 0, dealii::ExcMessage(error));
      return time;
    }
  } // namespace



  void
  MaterialParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    using namespace dealii::Patterns;
    prm.enter_subsection("Material");
    prm.declare_entry("Young's modulus",
                      "9e3",
                      Double(0),
                      "Instantaneous Young's modulus E0 [Pa].");
    prm.declare_entry("Poisson's ratio",
                      "0.5",
                      Double(-1, 0.5),
                      "Poisson's ratio; 0.5 is exactly incompressible (the "
                      "fluid model is always incompressible).");
    prm.declare_entry("Alpha",
                      "0.2",
                      Double(0, 1),
                      "Long-term shear modulus over the instantaneous one, "
                      "G_inf / G0, in [0, 1].");
    prm.declare_entry(
      "Relaxation time",
      "10",
      Double(0),
      "Relaxation time lambda1 of the Maxwell branch [s], > 0.");
    prm.declare_entry("Beta",
                      "0.2",
                      Double(0, 1),
                      "Retardation ratio lambda2 / lambda1 of the fluid model, "
                      "in [0, 1). The solid model ignores it.");
    prm.declare_entry(
      "Remodelling time",
      "inf",
      Anything(),
      "Fluid model only: time lambda_r [s] with which the equilibrium "
      "branch's tensor B relaxes towards I (tissue remodelling), > 0; "
      "inf (the paper's law) keeps B for ever. The solid model ignores it.");
    prm.declare_entry("Prony series",
                      "",
                      Anything(),
                      "Solid model only: an explicit Prony series replacing "
                      "Alpha and Relaxation time, as a comma-separated list of "
                      "g:tau pairs, each a branch with shear modulus g G0 and "
                      "relaxation time tau [s]; G_inf = (1 - sum g) G0. "
                      "Example: 0.5:1, 0.3:10. Empty: one branch "
                      "(1 - Alpha):Relaxation time.");
    prm.leave_subsection();
  }



  void
  MaterialParameters::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Material");
    youngs_modulus                = prm.get_double("Young's modulus");
    poissons_ratio                = prm.get_double("Poisson's ratio");
    alpha                         = prm.get_double("Alpha");
    relaxation_time               = prm.get_double("Relaxation time");
    beta                          = prm.get_double("Beta");
    const std::string remodelling = prm.get("Remodelling time");
    const std::string prony       = prm.get("Prony series");
    prm.leave_subsection();

    using dealii::ExcMessage;
    AssertThrow(youngs_modulus > 0,
                ExcMessage("Material/Young's modulus must be positive."));
    AssertThrow(poissons_ratio > -1,
                ExcMessage("Material/Poisson's ratio must lie in (-1, 0.5]."));
    AssertThrow(relaxation_time > 0,
                ExcMessage("Material/Relaxation time must be positive."));
    AssertThrow(beta < 1, ExcMessage("Material/Beta must lie in [0, 1)."));
    remodelling_time = parse_remodelling_time(remodelling);

    prony_series.clear();
    double sum_g = 0;
    for (const std::string &pair : dealii::Utilities::split_string_list(prony))
      {
        const auto parts = dealii::Utilities::split_string_list(pair, ':');
        AssertThrow(parts.size() == 2,
                    ExcMessage("Material/Prony series: '" + pair +
                               "' is not a g:tau pair."));
        double g = 0, tau = 0;
        try
          {
            g   = dealii::Utilities::string_to_double(parts[0]);
            tau = dealii::Utilities::string_to_double(parts[1]);
          }
        catch (...)
          {
            AssertThrow(false,
                        ExcMessage("Material/Prony series: '" + pair +
                                   "' does not hold two numbers g:tau."));
          }
        AssertThrow(g > 0 && tau > 0,
                    ExcMessage("Material/Prony series: in '" + pair +
                               "' both g and tau must be positive."));
        sum_g += g;
        prony_series.emplace_back(g, tau);
      }
    AssertThrow(sum_g <= 1 + 1e-12,
                ExcMessage("Material/Prony series: the moduli g must add up "
                           "to at most 1 (G_inf = (1 - sum g) G0 >= 0)."));
  }



  double
  MaterialParameters::equilibrium_shear_modulus() const
  {
    double g_branches = 0;
    for (const MaxwellBranch &branch : maxwell_branches())
      g_branches += branch.shear_modulus;
    return std::max(instantaneous_shear_modulus() - g_branches, 0.);
  }



  std::vector<MaxwellBranch>
  MaterialParameters::maxwell_branches() const
  {
    const double               G0 = instantaneous_shear_modulus();
    std::vector<MaxwellBranch> branches;
    if (prony_series.empty())
      {
        if (alpha < 1)
          branches.push_back({(1 - alpha) * G0, relaxation_time});
      }
    else
      for (const auto &[g, tau] : prony_series)
        branches.push_back({g * G0, tau});
    return branches;
  }
} // namespace Spheroid
