#include <spheroid/verification/drop_relaxation.h>

#include <algorithm>
#include <cmath>

namespace Spheroid
{
  namespace Verification
  {
    DropRelaxation::DropRelaxation(const MaterialParameters &material,
                                   const double              radius,
                                   const double              surface_tension)
      : k(20 * surface_tension / (19 * radius))
    {
      const double G0     = material.youngs_modulus / 3;
      const double alpha  = material.alpha;
      const double beta   = material.beta;
      const double lambda = material.relaxation_time;
      solvent_viscosity   = (1 - alpha) * beta * lambda * G0;
      equilibrium_modulus = alpha * G0;
      branches.push_back({(1 - alpha) * (1 - beta) * G0, lambda});
      // Remodelling turns the spring into a second Maxwell element.
      if (std::isfinite(material.remodelling_time))
        {
          branches.push_back({equilibrium_modulus, material.remodelling_time});
          equilibrium_modulus = 0;
        }
      // A branch without stiffness has no pole and adds no exponential.
      branches.erase(std::remove_if(branches.begin(),
                                    branches.end(),
                                    [](const Branch &b) {
                                      return !(b.modulus > 0);
                                    }),
                     branches.end());

      // P + k rises from -infinity to +infinity between consecutive poles
      // -1/lambda and from -infinity to G_inf + k > 0 between the last pole
      // and 0, so each interval brackets one root.  Bisection evaluates only
      // interior points and never meets a pole.
      std::vector<double> poles;
      for (const Branch &b : branches)
        poles.push_back(-1 / b.relaxation_time);
      std::sort(poles.begin(), poles.end());
      std::vector<double> edges;
      if (solvent_viscosity > 0)
        {
          // Below the lowest pole P + k falls to -infinity as eta_s s.
          double low = poles.empty() ? -1. : 2 * poles.front();
          while (response(low) + k > 0)
            low *= 2;
          edges.push_back(low);
        }
      edges.insert(edges.end(), poles.begin(), poles.end());
      edges.push_back(0);
      for (unsigned int i = 0; i + 1 < edges.size(); ++i)
        {
          double lower = edges[i], upper = edges[i + 1];
          for (unsigned int iteration = 0; iteration < 200; ++iteration)
            {
              const double middle = 0.5 * (lower + upper);
              if (middle <= lower || middle >= upper)
                break;
              (response(middle) + k < 0 ? lower : upper) = middle;
            }
          const double root = 0.5 * (lower + upper);
          roots.push_back(root);
          weights.push_back(-k / (root * response_derivative(root)));
        }
    }



    double
    DropRelaxation::response(const double s) const
    {
      double P = solvent_viscosity * s + equilibrium_modulus;
      for (const Branch &b : branches)
        P += b.modulus * b.relaxation_time * s / (1 + b.relaxation_time * s);
      return P;
    }



    double
    DropRelaxation::response_derivative(const double s) const
    {
      double dP = solvent_viscosity;
      for (const Branch &b : branches)
        {
          const double denominator = 1 + b.relaxation_time * s;
          dP += b.modulus * b.relaxation_time / (denominator * denominator);
        }
      return dP;
    }



    double
    DropRelaxation::arrested_ratio() const
    {
      return equilibrium_modulus / (equilibrium_modulus + k);
    }



    double
    DropRelaxation::deformation_ratio(const double t) const
    {
      double D = arrested_ratio();
      for (unsigned int i = 0; i < roots.size(); ++i)
        D += weights[i] * std::exp(roots[i] * t);
      return D;
    }
  } // namespace Verification
} // namespace Spheroid
