#include <spheroid/solid/viscoelastic_law.h>

#include <cmath>

namespace Spheroid
{
  namespace Solid
  {
    using namespace dealii;

    template <int dim>
    ViscoelasticLaw<dim>::ViscoelasticLaw(const MaterialParameters &material)
      : inverse_volumetric_modulus(1. / material.volumetric_modulus())
      , equilibrium_modulus(material.equilibrium_shear_modulus())
      , branches(material.maxwell_branches())
    {
      set_time_step(1.);
    }



    template <int dim>
    ViscoelasticState<dim>
    ViscoelasticLaw<dim>::initial_state() const
    {
      ViscoelasticState<dim> state;
      state.internal_tensors.assign(branches.size(),
                                    unit_symmetric_tensor<dim>());
      state.inverse_right_cauchy_green = unit_symmetric_tensor<dim>();
      return state;
    }



    template <int dim>
    void
    ViscoelasticLaw<dim>::set_time_step(const double dt)
    {
      weights.clear();
      tangent_shear_modulus_ = equilibrium_modulus;
      for (const MaxwellBranch &branch : branches)
        {
          weights.push_back(exponential_weights(dt, branch.relaxation_time));
          tangent_shear_modulus_ +=
            branch.shear_modulus * (1 - weights.back().weight_new);
        }
    }



    template <int dim>
    SymmetricTensor<2, dim>
    ViscoelasticLaw<dim>::kirchhoff_stress_without_pressure(
      const Tensor<2, dim>         &F,
      const ViscoelasticState<dim> &state) const
    {
      const SymmetricTensor<2, dim> I = unit_symmetric_tensor<dim>();
      // G_inf (B - I)
      SymmetricTensor<2, dim> tau =
        equilibrium_modulus * (symmetrize(F * transpose(F)) - I);
      // Over the step F H_i F^T = F Hhat_i F^T + w_new I, since F C^-1 F^T = I.
      for (unsigned int i = 0; i < branches.size(); ++i)
        {
          const SymmetricTensor<2, dim> H_hat =
            weights[i].decay * state.internal_tensors[i] +
            weights[i].weight_old * state.inverse_right_cauchy_green;
          const SymmetricTensor<2, dim> pushed_forward =
            symmetrize(F * static_cast<Tensor<2, dim>>(H_hat) * transpose(F));
          tau += branches[i].shear_modulus *
                 (pushed_forward - (1 - weights[i].weight_new) * I);
        }
      return tau;
    }



    template <int dim>
    SymmetricTensor<2, dim>
    ViscoelasticLaw<dim>::kirchhoff_stress(
      const Tensor<2, dim>         &F,
      const double                  pressure,
      const ViscoelasticState<dim> &state) const
    {
      return kirchhoff_stress_without_pressure(F, state) -
             (determinant(F) * pressure) * unit_symmetric_tensor<dim>();
    }



    template <int dim>
    SymmetricTensor<4, dim>
    ViscoelasticLaw<dim>::spatial_tangent(const Tensor<2, dim> &F,
                                          const double          pressure) const
    {
      const double pJ = pressure * determinant(F);
      return 2 * (tangent_shear_modulus_ + pJ) * identity_tensor<dim>() -
             pJ * outer_product(unit_symmetric_tensor<dim>(),
                                unit_symmetric_tensor<dim>());
    }



    template <int dim>
    ViscoelasticState<dim>
    ViscoelasticLaw<dim>::updated_state(
      const Tensor<2, dim>         &F,
      const ViscoelasticState<dim> &state) const
    {
      ViscoelasticState<dim> updated;
      updated.inverse_right_cauchy_green = invert(symmetrize(transpose(F) * F));
      updated.internal_tensors.resize(branches.size());
      for (unsigned int i = 0; i < branches.size(); ++i)
        updated.internal_tensors[i] =
          weights[i].decay * state.internal_tensors[i] +
          weights[i].weight_old * state.inverse_right_cauchy_green +
          weights[i].weight_new * updated.inverse_right_cauchy_green;
      return updated;
    }



    template class ViscoelasticLaw<2>;
    template class ViscoelasticLaw<3>;
  } // namespace Solid
} // namespace Spheroid
