#ifndef spheroid_verification_drop_relaxation_h
#define spheroid_verification_drop_relaxation_h

#include <spheroid/core/material_parameters.h>

#include <vector>

namespace Spheroid
{
  namespace Verification
  {
    /**
     * The exact shape relaxation of a slightly deformed drop of the fluid
     * law in vacuum: the second-mode amplitude D(t) of a drop of radius R
     * and surface tension gamma that starts deformed and stress free (B =
     * A1 = I in the deformed shape).
     *
     * A Newtonian drop of viscosity eta obeys eta dD/dt = -k D with the
     * restoring modulus k = 20 gamma / (19 R), the rate 20/19 gamma / (eta
     * R) of Taylor (1932) and Rallison (1984) for a drop in vacuum.  The
     * linearised fluid law is the linear viscoelastic material with the
     * relaxation modulus G(t) = eta_s delta(t) + G_inf + G_m exp(-t /
     * lambda1) (and G_inf exp(-t / lambda_r) with remodelling), and the
     * correspondence principle replaces eta s by P(s) = s G^(s) in the
     * Laplace transform, the strain measured from the initial shape:
     *
     *   D^(s) / D0 = P(s) / (s (P(s) + k)),
     *   P(s) = eta_s s + G_inf + G_m lambda1 s / (1 + lambda1 s).
     *
     * The inverse is a sum of exponentials: D(t) / D0 = G_inf / (G_inf + k)
     * + sum_i c_i exp(s_i t), s_i the roots of P(s) + k = 0 (one in each
     * interval between the poles -1 / lambda of P, one below the lowest when
     * eta_s > 0; two for the paper's law, three with remodelling) and c_i =
     * -k / (s_i P'(s_i)).  The first term is the deformation the paper's
     * law keeps for ever (the spring G_inf balances surface tension); a
     * finite remodelling time removes it.
     *
     * The moduli are written out from the law in doc/fluid-model.md, not
     * taken from the fluid code.
     */
    class DropRelaxation
    {
    public:
      DropRelaxation(const MaterialParameters &material,
                     const double              radius,
                     const double              surface_tension);

      /// k = 20 gamma / (19 R) [Pa].
      double
      restoring_modulus() const
      {
        return k;
      }

      /// D(t) / D0 for t > 0.
      double
      deformation_ratio(const double t) const;

      /// lim D(t) / D0 for t -> infinity: G_inf / (G_inf + k), 0 with
      /// remodelling.
      double
      arrested_ratio() const;

      /// The exponents s_i [1/s], all negative, in increasing order.
      const std::vector<double> &
      exponents() const
      {
        return roots;
      }

      /// The amplitudes c_i of the exponentials.
      const std::vector<double> &
      amplitudes() const
      {
        return weights;
      }

      /// P(s) = s G^(s) [Pa] for real s.
      double
      response(const double s) const;

      /// dP/ds [Pa s].
      double
      response_derivative(const double s) const;

    private:
      struct Branch
      {
        double modulus;         ///< [Pa]
        double relaxation_time; ///< [s]
      };

      double              k;
      double              solvent_viscosity;   ///< eta_s [Pa s]
      double              equilibrium_modulus; ///< G_inf, 0 with remodelling
      std::vector<Branch> branches;
      std::vector<double> roots;
      std::vector<double> weights;
    };
  } // namespace Verification
} // namespace Spheroid

#endif
