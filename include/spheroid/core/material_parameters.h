#ifndef spheroid_core_material_parameters_h
#define spheroid_core_material_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <limits>
#include <vector>

namespace Spheroid
{
  /// One Maxwell element of a Prony series.
  struct MaxwellBranch
  {
    double shear_modulus;   ///< G_i [Pa]
    double relaxation_time; ///< tau_i [s]
  };

  /**
   * The material entries shared by both models (subsection "Material"):
   * instantaneous Young's modulus E0 and Poisson's ratio, the long-term
   * fraction alpha = G_inf/G0, the relaxation time lambda1 and, for the fluid,
   * the retardation ratio beta and the remodelling time lambda_r of the
   * equilibrium branch (infinite by default).  An optional explicit Prony
   * series replaces alpha and lambda1 for the solid.
   */
  struct MaterialParameters
  {
    static void
    declare_parameters(dealii::ParameterHandler &prm);
    void
    parse_parameters(dealii::ParameterHandler &prm);

    /// G0 = E0 / (2 (1 + nu)) [Pa].
    double
    instantaneous_shear_modulus() const
    {
      return youngs_modulus / (2 * (1 + poissons_ratio));
    }

    /// G_inf [Pa]: what is left of G0 once every branch has relaxed.
    double
    equilibrium_shear_modulus() const;

    /// The Maxwell branches of the solid: the Prony series if one is
    /// given, otherwise one branch G_1 = (1 - alpha) G0, tau_1 = lambda1.
    std::vector<MaxwellBranch>
    maxwell_branches() const;

    /// Lame's first parameter from E0 and nu, used as the bulk penalty of the
    /// compressible law; infinite for nu = 0.5.
    double
    volumetric_modulus() const
    {
      if (incompressible())
        return std::numeric_limits<double>::infinity();
      return youngs_modulus * poissons_ratio /
             ((1 + poissons_ratio) * (1 - 2 * poissons_ratio));
    }

    bool
    incompressible() const
    {
      return poissons_ratio >= 0.5;
    }

    double youngs_modulus  = 9e3;
    double poissons_ratio  = 0.5;
    double alpha           = 0.2;
    double relaxation_time = 10;
    double beta            = 0.2;
    /// lambda_r [s] of the fluid's B; infinite: B never relaxes.
    double remodelling_time = std::numeric_limits<double>::infinity();
    /// Pairs (g_i, tau_i) with G_i = g_i G0; empty: use alpha, lambda1.
    std::vector<std::pair<double, double>> prony_series;
  };
} // namespace Spheroid

#endif
