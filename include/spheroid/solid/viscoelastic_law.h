#ifndef spheroid_solid_viscoelastic_law_h
#define spheroid_solid_viscoelastic_law_h

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <spheroid/core/exponential_weights.h>
#include <spheroid/core/material_parameters.h>

#include <vector>

namespace Spheroid
{
  namespace Solid
  {
    using Spheroid::exponential_weights;
    using Spheroid::ExponentialWeights;

    /// History of one quadrature point at the start of a step.
    template <int dim>
    struct ViscoelasticState
    {
      /// Reference-frame internal tensors H_i, one per Maxwell branch.
      std::vector<dealii::SymmetricTensor<2, dim>> internal_tensors;
      /// C^-1 at the start of the step.
      dealii::SymmetricTensor<2, dim> inverse_right_cauchy_green;
    };

    /// a + factor b, tensor by tensor: a state moved along a derivative,
    /// or (factor -1) the difference of two states.
    template <int dim>
    ViscoelasticState<dim>
    add_scaled(const ViscoelasticState<dim> &a,
               const double                  factor,
               const ViscoelasticState<dim> &b)
    {
      ViscoelasticState<dim> sum = a;
      for (unsigned int i = 0; i < sum.internal_tensors.size(); ++i)
        sum.internal_tensors[i] += factor * b.internal_tensors[i];
      sum.inverse_right_cauchy_green += factor * b.inverse_right_cauchy_green;
      return sum;
    }

    /**
     * The finite-strain standard linear solid of doc/solid-model.md, in
     * Kirchhoff form:
     *
     *   tau = -J p I + G_inf (B - I) + sum_i G_i (F H_i F^T - I),
     *   dH_i/dt = (C^-1 - H_i) / tau_i,  H_i(0) = I,
     *
     * with the pressure p either a Lagrange multiplier for J = 1 (nu = 0.5)
     * or p = kappa (1 - J) (kappa = Lame's lambda from E0, nu).  At J = 1 it is
     * the fluid law of the paper (eqs. 17-19) with beta = 0.
     *
     * After set_time_step(dt) the branch tensors over the step are
     * H_i = Hhat_i + w_i C^-1 with Hhat_i fixed by the start of the step, so
     * the stress is an explicit function of F and the spatial tangent is
     * isotropic: 2 mu_eff I4 + p J (2 I4 - I (x) I),
     * mu_eff = G_inf + sum_i G_i (1 - w_i).
     */
    template <int dim>
    class ViscoelasticLaw
    {
    public:
      explicit ViscoelasticLaw(const MaterialParameters &material);

      /// The state at t = 0: H_i = I, C^-1 = I.
      ViscoelasticState<dim>
      initial_state() const;

      /// Sets the step length used by all following stress evaluations.
      void
      set_time_step(const double dt);

      /// Kirchhoff stress without the pressure term [Pa].
      dealii::SymmetricTensor<2, dim>
      kirchhoff_stress_without_pressure(
        const dealii::Tensor<2, dim> &F,
        const ViscoelasticState<dim> &state) const;

      /// Total Kirchhoff stress tau = (above) - J p I [Pa].
      dealii::SymmetricTensor<2, dim>
      kirchhoff_stress(const dealii::Tensor<2, dim> &F,
                       const double                  pressure,
                       const ViscoelasticState<dim> &state) const;

      /// mu_eff of the spatial tangent for the current step [Pa].
      double
      tangent_shear_modulus() const
      {
        return tangent_shear_modulus_;
      }

      /// The full spatial tangent (Lie derivative of tau over the rate of
      /// deformation).
      dealii::SymmetricTensor<4, dim>
      spatial_tangent(const dealii::Tensor<2, dim> &F,
                      const double                  pressure) const;

      /**
       * The block of the consistent tangent of int tau : grad(delta_u) dV
       * between two displacement test functions N_I e_a and N_K e_b of a
       * mesh of dimension @p mesh_dim (a, b < mesh_dim): the spatial tangent
       * contracted with their spatial gradients plus the geometric term, in
       * the form that the tangent's isotropy allows (a few products per
       * entry instead of a contraction with a fourth-order tensor):
       *
       *   K_ab = (mu + pJ) (delta_ab gI.gK + gI_b gK_a) - pJ gI_a gK_b
       *          + delta_ab (tau gI).gK
       *          - pJ (delta_b0 gI_a hK + delta_a0 hI gK_b)
       *          + delta_a0 delta_b0 (2 (mu + pJ) - pJ + tau_thth) hI hK,
       *
       * with g the spatial gradients of N_I and N_K in the mesh's plane,
       * @p tau_gI = tau gI, h their hoop gradients N/r (axisymmetric
       * scenes, where a = 0 is r; 0 otherwise), mu the step's tangent
       * shear modulus and pJ = pressure J.  Times @p JxW, added to
       * @p block.  The unit test viscoelastic_law checks it against
       * spatial_tangent().
       */
      template <int mesh_dim>
      void
      add_tangent_block(const dealii::Tensor<1, mesh_dim> &gI,
                        const dealii::Tensor<1, mesh_dim> &tau_gI,
                        const double                       hI,
                        const dealii::Tensor<1, mesh_dim> &gK,
                        const double                       hK,
                        const double                       pJ,
                        const double                       tau_hoop,
                        const double                       JxW,
                        dealii::Tensor<2, mesh_dim>       &block) const
      {
        const double mu_pJ    = (tangent_shear_modulus_ + pJ) * JxW;
        const double pJ_w     = pJ * JxW;
        const double diagonal = mu_pJ * (gI * gK) + (tau_gI * gK) * JxW;
        for (unsigned int a = 0; a < mesh_dim; ++a)
          for (unsigned int b = 0; b < mesh_dim; ++b)
            block[a][b] += mu_pJ * gI[b] * gK[a] - pJ_w * gI[a] * gK[b] +
                           (a == b ? diagonal : 0.);
        if (hI == 0 && hK == 0)
          return;
        for (unsigned int a = 0; a < mesh_dim; ++a)
          {
            block[a][0] -= pJ_w * gI[a] * hK;
            block[0][a] -= pJ_w * hI * gK[a];
          }
        block[0][0] += (2 * mu_pJ - pJ_w + tau_hoop * JxW) * hI * hK;
      }

      /// The state at the end of the current step, for deformation @p F.
      ViscoelasticState<dim>
      updated_state(const dealii::Tensor<2, dim> &F,
                    const ViscoelasticState<dim> &state) const;

      /// Pressure constraint g(J, p) = (J - 1) + p / kappa (zero at
      /// equilibrium); 1/kappa = 0 for nu = 0.5.
      double
      pressure_constraint(const double J, const double pressure) const
      {
        return (J - 1) + inverse_volumetric_modulus * pressure;
      }

      /// 1/kappa [1/Pa]; zero for an incompressible material.
      double inverse_volumetric_modulus;

    private:
      double                          equilibrium_modulus;
      std::vector<MaxwellBranch>      branches;
      std::vector<ExponentialWeights> weights;
      double                          tangent_shear_modulus_;
    };
  } // namespace Solid
} // namespace Spheroid

#endif
