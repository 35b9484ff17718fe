#ifndef spheroid_fluid_fluid_law_h
#define spheroid_fluid_fluid_law_h

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <spheroid/core/exponential_weights.h>
#include <spheroid/core/material_parameters.h>

namespace Spheroid
{
  namespace Fluid
  {
    /**
     * The paper's fluid law (eqs. 17-19) as three elements in parallel
     * (doc/fluid-model.md):
     *
     *   tau = 2 eta_s D + G_inf (B - I) + G_m (A1 - I),
     *   upper-convected derivative of B  = (I - B) / lambda_r,
     *   upper-convected derivative of A1 = (I - A1) / lambda1,
     *
     * with G_inf = alpha G0, G_m = (1 - alpha)(1 - beta) G0,
     * eta_s = (1 - alpha) beta lambda1 G0 and G0 = E0 / 3 (the fluid is
     * incompressible whatever Poisson's ratio says).  A1 is the paper's
     * Maxwell tensor.  The remodelling time lambda_r is infinite in the
     * paper: B is then the left Cauchy-Green tensor of the whole
     * deformation; a finite lambda_r lets the equilibrium branch forget it.
     */
    struct FluidModuli
    {
      explicit FluidModuli(const MaterialParameters &material);

      double instantaneous_modulus; ///< G0 [Pa]
      double equilibrium_modulus;   ///< G_inf [Pa]
      double maxwell_modulus;       ///< G_m [Pa]
      double relaxation_time;       ///< lambda1 [s]
      double remodelling_time;      ///< lambda_r [s], infinite: none
      double solvent_viscosity;     ///< eta_s [Pa s]
      /// k of A2 = (1 - k) B + k A1 (the paper's second tensor).
      double paper_blend;
    };

    /// The two elastic tensors carried by the fluid.
    template <int dim>
    struct ElasticTensors
    {
      dealii::SymmetricTensor<2, dim> maxwell; ///< A1
      dealii::SymmetricTensor<2, dim> total;   ///< B

      /// Both tensors equal to I: the undeformed state.
      static ElasticTensors
      identity();
    };

    /**
     * The stress linearised in the velocity gradient L of a step, as the
     * Stokes problem of the step needs it: tau(L) = tau_start + L Q + Q L^T
     * + 2 eta_s D + O(|dt L|^2).  Q (an "elastic viscosity" tensor of order
     * G dt) is what keeps the Stokes problem well posed for beta -> 0.
     */
    template <int dim>
    struct StressPredictor
    {
      dealii::SymmetricTensor<2, dim> stress_at_start;   ///< tau_start [Pa]
      dealii::SymmetricTensor<2, dim> elastic_viscosity; ///< Q [Pa s]
    };

    /**
     * Point-wise time integration of the fluid law.  Over a step of length dt
     * with a constant velocity gradient L, the deformation of the step is
     * M = exp(dt L), approximated by the Cayley (Crank-Nicolson) form
     * (I - dt L/2)^-1 (I + dt L/2): second order, exact for shear, and
     * M X M^T stays positive definite for any positive definite X.  Then
     *
     *   B_new  = decay_r M B M^T + weight_old_r M M^T + weight_new_r I,
     *   A1_new = decay M A1 M^T + weight_old M M^T + weight_new I,
     *
     * which is the exact solution of the relaxation in the frame convected
     * over the step (there, A1 obeys dY/dt = (M^-1 M^-T - Y)/lambda1, the
     * solid's law for H) with M^-1 M^-T taken linear over the step; B does
     * the same with lambda_r (weights with the subscript r), and without
     * remodelling (lambda_r infinite) its update is B_new = M B M^T.  The
     * update is stable for any lambda1/dt and tends to the Newtonian limit
     * A1 - I = 2 lambda1 D for lambda1 << dt.
     *
     * Advection is not part of this class: the tensors passed in are the
     * ones transported to the point over the step.
     */
    template <int dim>
    class FluidLaw
    {
    public:
      explicit FluidLaw(const MaterialParameters &material);

      const FluidModuli &
      moduli() const
      {
        return moduli_;
      }

      /// Sets the step length used by the following updates.
      void
      set_time_step(const double dt);

      /// False if the Cayley form of exp(dt L) does not exist or reverses
      /// orientation: the step is then too long for this velocity gradient.
      bool
      admissible(const dealii::Tensor<2, dim> &velocity_gradient) const;

      /// M, the deformation gradient of the step (Cayley form).
      dealii::Tensor<2, dim>
      step_deformation(const dealii::Tensor<2, dim> &velocity_gradient) const;

      /// The tensors at the end of the step.
      ElasticTensors<dim>
      updated_tensors(const ElasticTensors<dim>    &transported,
                      const dealii::Tensor<2, dim> &velocity_gradient) const;

      /// tau = 2 eta_s D + G_inf (B - I) + G_m (A1 - I) [Pa].
      dealii::SymmetricTensor<2, dim>
      extra_stress(const dealii::SymmetricTensor<2, dim> &rate_of_strain,
                   const ElasticTensors<dim>             &tensors) const;

      /// tau_start and Q of StressPredictor for the transported tensors.
      StressPredictor<dim>
      stress_predictor(const ElasticTensors<dim> &transported) const;

      /// The paper's A2 = (1 - k) B + k A1, k = (1-a)(1-b) / (1 - (1-a) b),
      /// so that eq. 17 reads tau = 2 eta_s D + (1 - (1-a) b) G0 (A2 - I).
      dealii::SymmetricTensor<2, dim>
      paper_tensor(const ElasticTensors<dim> &tensors) const;

    private:
      /// M X M^T for the step deformation M.
      static dealii::SymmetricTensor<2, dim>
      push_forward(const dealii::Tensor<2, dim>          &M,
                   const dealii::SymmetricTensor<2, dim> &X);

      FluidModuli        moduli_;
      double             time_step;
      ExponentialWeights weights;
      /// Whether B relaxes (lambda_r finite), and its weights if it does.
      bool               remodels;
      ExponentialWeights remodelling_weights;
    };
  } // namespace Fluid
} // namespace Spheroid

#endif
