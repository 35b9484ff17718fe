#include <spheroid/fluid/fluid_law.h>

#include <cmath>

namespace Spheroid
{
  namespace Fluid
  {
    using namespace dealii;

    FluidModuli::FluidModuli(const MaterialParameters &material)
      : instantaneous_modulus(material.youngs_modulus / 3)
      , equilibrium_modulus(material.alpha * instantaneous_modulus)
      , maxwell_modulus((1 - material.alpha) * (1 - material.beta) *
                        instantaneous_modulus)
      , relaxation_time(material.relaxation_time)
      , remodelling_time(material.remodelling_time)
      , solvent_viscosity((1 - material.alpha) * material.beta *
                          material.relaxation_time * instantaneous_modulus)
      , paper_blend((1 - material.alpha) * (1 - material.beta) /
                    (1 - (1 - material.alpha) * material.beta))
    {}



    template <int dim>
    ElasticTensors<dim>
    ElasticTensors<dim>::identity()
    {
      return {unit_symmetric_tensor<dim>(), unit_symmetric_tensor<dim>()};
    }



    template <int dim>
    FluidLaw<dim>::FluidLaw(const MaterialParameters &material)
      : moduli_(material)
      , remodels(std::isfinite(material.remodelling_time))
    {
      set_time_step(1.);
    }



    template <int dim>
    void
    FluidLaw<dim>::set_time_step(const double dt)
    {
      time_step = dt;
      weights   = exponential_weights(dt, moduli_.relaxation_time);
      // Without remodelling the updates of B take the paper's M B M^T
      // itself, so that no result of the paper's law changes in the last
      // bit; these weights (no decay) are then unused.
      remodelling_weights =
        remodels ? exponential_weights(dt, moduli_.remodelling_time) :
                   ExponentialWeights{1, 0, 0};
    }



    template <int dim>
    bool
    FluidLaw<dim>::admissible(const Tensor<2, dim> &velocity_gradient) const
    {
      const Tensor<2, dim> half_step = 0.5 * time_step * velocity_gradient;
      const Tensor<2, dim> I         = unit_symmetric_tensor<dim>();
      return determinant(I - half_step) > 0 && determinant(I + half_step) > 0;
    }



    template <int dim>
    Tensor<2, dim>
    FluidLaw<dim>::step_deformation(
      const Tensor<2, dim> &velocity_gradient) const
    {
      const Tensor<2, dim> half_step = 0.5 * time_step * velocity_gradient;
      const Tensor<2, dim> I         = unit_symmetric_tensor<dim>();
      return invert(I - half_step) * (I + half_step);
    }



    template <int dim>
    ElasticTensors<dim>
    FluidLaw<dim>::updated_tensors(
      const ElasticTensors<dim> &transported,
      const Tensor<2, dim>      &velocity_gradient) const
    {
      const Tensor<2, dim>          M = step_deformation(velocity_gradient);
      const SymmetricTensor<2, dim> I = unit_symmetric_tensor<dim>();
      const SymmetricTensor<2, dim> stretch = push_forward(M, I);
      ElasticTensors<dim>           updated;
      if (remodels)
        updated.total =
          remodelling_weights.decay * push_forward(M, transported.total) +
          remodelling_weights.weight_old * stretch +
          remodelling_weights.weight_new * I;
      else
        updated.total = push_forward(M, transported.total);
      updated.maxwell = weights.decay * push_forward(M, transported.maxwell) +
                        weights.weight_old * stretch + weights.weight_new * I;
      return updated;
    }



    template <int dim>
    SymmetricTensor<2, dim>
    FluidLaw<dim>::push_forward(const Tensor<2, dim>          &M,
                                const SymmetricTensor<2, dim> &X)
    {
      // Symmetrised against round-off.
      return symmetrize(Tensor<2, dim>(M * Tensor<2, dim>(X) * transpose(M)));
    }



    template <int dim>
    SymmetricTensor<2, dim>
    FluidLaw<dim>::extra_stress(const SymmetricTensor<2, dim> &rate_of_strain,
                                const ElasticTensors<dim>     &tensors) const
    {
      const SymmetricTensor<2, dim> I = unit_symmetric_tensor<dim>();
      return 2 * moduli_.solvent_viscosity * rate_of_strain +
             moduli_.equilibrium_modulus * (tensors.total - I) +
             moduli_.maxwell_modulus * (tensors.maxwell - I);
    }



    template <int dim>
    StressPredictor<dim>
    FluidLaw<dim>::stress_predictor(
      const ElasticTensors<dim> &transported) const
    {
      // With M = I + dt L + O(dt^2):
      // A1_new = decay (A1 + dt (L A1 + A1 L^T)) + weight_old dt (L + L^T)
      //          + (weight_old + weight_new) I, and decay + weights = 1;
      // B_new is the same with the remodelling weights (B + dt (L B + B L^T)
      // without remodelling).
      const SymmetricTensor<2, dim> I = unit_symmetric_tensor<dim>();
      // B's part of tau_start and of Q / (dt G_inf).
      SymmetricTensor<2, dim> total_start = transported.total - I;
      SymmetricTensor<2, dim> total_rate  = transported.total;
      if (remodels)
        {
          const ExponentialWeights &r = remodelling_weights;
          total_start                 = r.decay * (transported.total - I);
          total_rate = r.decay * transported.total + r.weight_old * I;
        }
      StressPredictor<dim> predictor;
      predictor.stress_at_start =
        moduli_.equilibrium_modulus * total_start +
        moduli_.maxwell_modulus * weights.decay * (transported.maxwell - I);
      predictor.elastic_viscosity =
        time_step *
        (moduli_.equilibrium_modulus * total_rate +
         moduli_.maxwell_modulus *
           (weights.decay * transported.maxwell + weights.weight_old * I));
      return predictor;
    }



    template <int dim>
    SymmetricTensor<2, dim>
    FluidLaw<dim>::paper_tensor(const ElasticTensors<dim> &tensors) const
    {
      return (1 - moduli_.paper_blend) * tensors.total +
             moduli_.paper_blend * tensors.maxwell;
    }



    template struct ElasticTensors<2>;
    template struct ElasticTensors<3>;
    template class FluidLaw<2>;
    template class FluidLaw<3>;
  } // namespace Fluid
} // namespace Spheroid
