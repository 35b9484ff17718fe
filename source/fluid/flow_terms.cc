// The bulk terms of the fluid's momentum balance, each on the values of one
// FlowScratch.  A velocity shape function is N_I e_a (node I, component a),
// so the kernels work on node pairs (I, J) and components (a, b), with
// g = grad N.

#include <spheroid/fluid/flow_terms.h>

#include <array>

namespace Spheroid
{
  namespace Fluid
  {
    using namespace dealii;

    namespace
    {
      const UpdateFlags flow_flags = update_values | update_gradients |
                                     update_quadrature_points |
                                     update_JxW_values;
    }

    template <int dim>
    FlowScratch<dim>::FlowScratch(const Mapping<dim>       &mapping,
                                  const FESystem<dim>      &flow_fe,
                                  const FiniteElement<dim> &scalar_fe,
                                  const Quadrature<dim>    &quadrature,
                                  const Geometry::SampleGeometry<dim> &geometry,
                                  const bool with_old_velocity)
      : geometry(geometry)
      , axisymmetric(geometry.is_axisymmetric())
      , scalars(quadrature.size(), axisymmetric)
      , mapping(mapping)
      , flow_fe(flow_fe)
      , scalar_fe(scalar_fe)
      , cell_flow_values(mapping, flow_fe, quadrature, flow_flags)
      , cell_scalar_values(mapping, scalar_fe, quadrature, update_values)
      , flow_values(&cell_flow_values)
      , scalar_values(&cell_scalar_values)
      , with_old_velocity(with_old_velocity)
    {
      const unsigned int n_nodes = flow_fe.base_element(0).n_dofs_per_cell();
      node_dofs.resize(n_nodes);
      for (unsigned int i = 0; i < flow_fe.n_dofs_per_cell(); ++i)
        {
          const auto [component, index] = flow_fe.system_to_component_index(i);
          if (component < dim)
            node_dofs[index][component] = i;
          else
            {
              pressure_dofs.push_back(i);
              is_jump_dof.push_back(component > dim);
            }
        }
      N.resize(n_nodes);
      g.resize(n_nodes);
      hoop.resize(n_nodes);
      psi.resize(pressure_dofs.size());
    }



    template <int dim>
    void
    FlowScratch<dim>::reinit(
      const typename DoFHandler<dim>::active_cell_iterator &flow_cell,
      const typename DoFHandler<dim>::active_cell_iterator &scalar_cell,
      const TransportedFields<dim>                         &transported,
      const FlowVector                                     &old_flow,
      const double                                          indicator)
    {
      use_values(cell_flow_values,
                 cell_scalar_values,
                 flow_cell,
                 scalar_cell,
                 transported,
                 old_flow);
      fixed_indicator = indicator;
      jump_factor     = 0;
    }



    template <int dim>
    void
    FlowScratch<dim>::reinit(
      const typename DoFHandler<dim>::active_cell_iterator &flow_cell,
      const typename DoFHandler<dim>::active_cell_iterator &scalar_cell,
      const TransportedFields<dim>                         &transported,
      const FlowVector                                     &old_flow,
      const Quadrature<dim>                                &part,
      const double                                          indicator,
      const bool                                            jump_active)
    {
      // The parts' points differ from cell to cell, so their shape values
      // are computed anew (only cut cells come here).
      part_flow_values =
        std::make_unique<FEValues<dim>>(mapping, flow_fe, part, flow_flags);
      part_scalar_values = std::make_unique<FEValues<dim>>(mapping,
                                                           scalar_fe,
                                                           part,
                                                           update_values);
      use_values(*part_flow_values,
                 *part_scalar_values,
                 flow_cell,
                 scalar_cell,
                 transported,
                 old_flow);
      fixed_indicator = indicator;
      jump_factor     = jump_active ? 1 - indicator : 0;
    }



    template <int dim>
    void
    FlowScratch<dim>::use_values(
      FEValues<dim>                                        &flow,
      FEValues<dim>                                        &scalar,
      const typename DoFHandler<dim>::active_cell_iterator &flow_cell,
      const typename DoFHandler<dim>::active_cell_iterator &scalar_cell,
      const TransportedFields<dim>                         &transported,
      const FlowVector                                     &old_flow)
    {
      flow_values   = &flow;
      scalar_values = &scalar;
      flow_values->reinit(flow_cell);
      scalar_values->reinit(scalar_cell);
      scalars.evaluate(*scalar_values, transported);
      if (with_old_velocity)
        {
          old_velocity.resize(n_points());
          (*flow_values)[FEValuesExtractors::Vector(0)].get_function_values(
            old_flow, old_velocity);
        }
    }



    template <int dim>
    void
    FlowScratch<dim>::select_point(const unsigned int point, const double eps)
    {
      q   = point;
      x   = flow_values->quadrature_point(q);
      JxW = flow_values->JxW(q) * geometry.measure_weight(x);
      H   = fixed_indicator >= 0 ? fixed_indicator :
                                   smoothed_heaviside(-scalars.level_set[q], eps);
      for (unsigned int I = 0; I < N.size(); ++I)
        {
          N[I]    = flow_values->shape_value(node_dofs[I][0], q);
          g[I]    = flow_values->shape_grad(node_dofs[I][0], q);
          hoop[I] = axisymmetric ? N[I] / x[0] : 0.;
        }
      for (unsigned int k = 0; k < pressure_dofs.size(); ++k)
        psi[k] = flow_values->shape_value(pressure_dofs[k], q) *
                 (is_jump_dof[k] ? jump_factor : 1.);
    }



    template <int dim>
    void
    FlowScratch<dim>::pin_pressure_jump(FlowCellSystem &cell,
                                        const double    scale) const
    {
      for (unsigned int k = 0; k < pressure_dofs.size(); ++k)
        if (is_jump_dof[k])
          cell.matrix(pressure_dofs[k], pressure_dofs[k]) += scale;
    }



    template <int dim>
    ViscoelasticStokesTerm<dim>::ViscoelasticStokesTerm(
      const FluidLaw<3> &law,
      const double       ambient_viscosity)
      : law(law)
      , ambient_viscosity(ambient_viscosity)
    {}



    template <int dim>
    void
    ViscoelasticStokesTerm<dim>::add(const FlowScratch<dim> &s,
                                     const FlowStep<dim> &,
                                     FlowCellSystem &cell) const
    {
      // Per node pair and components:
      //   2 eta D(N_J e_b) : D(N_I e_a) = eta (delta_ab gI.gJ + gI_b gJ_a),
      //   H (L Q + Q L^T) : D(w)      = H (delta_ab (Q gJ).gI + gI_b (Q gJ)_a),
      // the pressure couplings -psi gI_a; axisymmetric, with the hoop rates
      // hI = N_I / r of the r components, 2 (eta + H Q_thth) hI hJ, the
      // coupling -psi hI and the right-hand side -H tau_thth hI.
      const double H   = s.H;
      const double JxW = s.JxW;
      const double eta =
        H * law.moduli().solvent_viscosity + (1 - H) * ambient_viscosity;
      const StressPredictor<3> predictor =
        law.stress_predictor(s.scalars.tensors(s.q));
      const Tensor<2, dim> Q = leading_block<dim>(predictor.elastic_viscosity);
      const SymmetricTensor<2, dim> tau_start =
        leading_block<dim>(predictor.stress_at_start);

      const unsigned int  n_nodes = s.N.size();
      const auto         &dofs    = s.node_dofs;
      FullMatrix<double> &A       = cell.matrix;
      // Q gJ of every node, on the stack: this runs at every quadrature
      // point (Q2 has 3^dim nodes).
      constexpr unsigned int                max_nodes = dim == 2 ? 9 : 27;
      std::array<Tensor<1, dim>, max_nodes> Qg;
      AssertIndexRange(n_nodes, max_nodes + 1);
      for (unsigned int I = 0; I < n_nodes; ++I)
        Qg[I] = Q * s.g[I];

      for (unsigned int I = 0; I < n_nodes; ++I)
        {
          const Tensor<1, dim> tau_g = tau_start * s.g[I];
          for (unsigned int a = 0; a < dim; ++a)
            cell.rhs(dofs[I][a]) -= H * tau_g[a] * JxW;
          for (unsigned int J = 0; J < n_nodes; ++J)
            {
              const double diagonal =
                eta * (s.g[I] * s.g[J]) + H * (Qg[J] * s.g[I]);
              for (unsigned int a = 0; a < dim; ++a)
                for (unsigned int b = 0; b < dim; ++b)
                  A(dofs[I][a], dofs[J][b]) +=
                    ((a == b ? diagonal : 0.) + eta * s.g[I][b] * s.g[J][a] +
                     H * s.g[I][b] * Qg[J][a]) *
                    JxW;
            }
          for (unsigned int k = 0; k < s.pressure_dofs.size(); ++k)
            for (unsigned int a = 0; a < dim; ++a)
              {
                const double coupling = -s.psi[k] * s.g[I][a] * JxW;
                A(dofs[I][a], s.pressure_dofs[k]) += coupling;
                A(s.pressure_dofs[k], dofs[I][a]) += coupling;
              }
        }

      if (s.axisymmetric)
        {
          const double Q_hoop    = predictor.elastic_viscosity[2][2];
          const double tau_hoop  = predictor.stress_at_start[2][2];
          const double hoop_hoop = 2 * (eta + H * Q_hoop) * JxW;
          for (unsigned int I = 0; I < n_nodes; ++I)
            {
              cell.rhs(dofs[I][0]) -= H * tau_hoop * s.hoop[I] * JxW;
              for (unsigned int J = 0; J < n_nodes; ++J)
                A(dofs[I][0], dofs[J][0]) += hoop_hoop * s.hoop[I] * s.hoop[J];
              for (unsigned int k = 0; k < s.pressure_dofs.size(); ++k)
                {
                  const double coupling = -s.psi[k] * s.hoop[I] * JxW;
                  A(dofs[I][0], s.pressure_dofs[k]) += coupling;
                  A(s.pressure_dofs[k], dofs[I][0]) += coupling;
                }
            }
        }
    }



    template <int dim>
    InertiaTerm<dim>::InertiaTerm(const double sample_density,
                                  const double ambient_density)
      : sample_density(sample_density)
      , ambient_density(ambient_density)
    {}



    template <int dim>
    void
    InertiaTerm<dim>::add(const FlowScratch<dim> &s,
                          const FlowStep<dim>    &step,
                          FlowCellSystem         &cell) const
    {
      // Per node pair rho N_I (N_J / dt + v_n . g_J) on each component, and
      // rho v_n / dt N_I on the right.
      const double rho = s.H * sample_density + (1 - s.H) * ambient_density;
      const Tensor<1, dim> &v_old = s.old_velocity[s.q];
      const double          dt    = step.length;
      for (unsigned int I = 0; I < s.N.size(); ++I)
        {
          for (unsigned int a = 0; a < dim; ++a)
            cell.rhs(s.node_dofs[I][a]) += rho * v_old[a] / dt * s.N[I] * s.JxW;
          for (unsigned int J = 0; J < s.N.size(); ++J)
            {
              const double value =
                rho * s.N[I] * (s.N[J] / dt + v_old * s.g[J]) * s.JxW;
              for (unsigned int a = 0; a < dim; ++a)
                cell.matrix(s.node_dofs[I][a], s.node_dofs[J][a]) += value;
            }
        }
    }



    template <int dim>
    SampleWeightTerm<dim>::SampleWeightTerm(const double weight_density)
      : weight_density(weight_density)
    {}



    template <int dim>
    void
    SampleWeightTerm<dim>::add(const FlowScratch<dim> &s,
                               const FlowStep<dim> &,
                               FlowCellSystem &cell) const
    {
      for (unsigned int I = 0; I < s.N.size(); ++I)
        cell.rhs(s.node_dofs[I][dim - 1]) -=
          s.H * weight_density * s.N[I] * s.JxW;
    }



    template <int dim>
    AmbientPlateForcing<dim>::AmbientPlateForcing(
      const Contact::Friction friction)
      : sticking(friction == Contact::Friction::sticking)
    {}



    template <int dim>
    std::vector<Tensor<2, dim>>
    AmbientPlateForcing<dim>::forcing(const Point<dim>    &x,
                                      const double         level_set,
                                      const FlowStep<dim> &step) const
    {
      const double eps = step.smoothing_width;
      // 1 where phi > 3 eps, 0 where phi < eps.
      const double ambient = 1 - smoothed_heaviside(2 * eps - level_set, eps);
      const std::vector<Contact::RigidPlate> &plates = step.plates.plates;
      std::vector<Tensor<2, dim>>             result(plates.size());
      for (unsigned int k = 0; k < plates.size(); ++k)
        {
          const double chi = smoothed_heaviside(
            plates[k].side * (x[dim - 1] - plates[k].position), eps);
          if (chi * ambient == 0)
            continue;
          Tensor<1, dim> n;
          n[dim - 1] = plates[k].side;
          result[k]  = step.ambient_penalty * chi * ambient *
                      (sticking ? Tensor<2, dim>(unit_symmetric_tensor<dim>()) :
                                  outer_product(n, n));
        }
      return result;
    }



    template <int dim>
    Tensor<1, dim>
    AmbientPlateForcing<dim>::plate_velocity(const FlowStep<dim> &step,
                                             const unsigned int   k)
    {
      Tensor<1, dim> v;
      v[dim - 1] = step.plates.plates[k].side * step.plate_velocity;
      return v;
    }



    template <int dim>
    void
    AmbientPlateForcing<dim>::add(const FlowScratch<dim> &s,
                                  const FlowStep<dim>    &step,
                                  FlowCellSystem         &cell) const
    {
      // P (v - v_p): the matrix P and the velocity it pulls towards.
      Tensor<2, dim>                    P;
      Tensor<1, dim>                    P_vp;
      const std::vector<Tensor<2, dim>> P_k =
        forcing(s.x, s.scalars.level_set[s.q], step);
      bool acts = false;
      for (unsigned int k = 0; k < P_k.size(); ++k)
        if (P_k[k].norm() > 0)
          {
            P += P_k[k];
            P_vp += P_k[k] * plate_velocity(step, k);
            acts = true;
          }
      if (!acts)
        return;
      for (unsigned int I = 0; I < s.N.size(); ++I)
        {
          for (unsigned int a = 0; a < dim; ++a)
            cell.rhs(s.node_dofs[I][a]) += P_vp[a] * s.N[I] * s.JxW;
          for (unsigned int J = 0; J < s.N.size(); ++J)
            {
              const double mass = s.N[I] * s.N[J] * s.JxW;
              for (unsigned int a = 0; a < dim; ++a)
                for (unsigned int b = 0; b < dim; ++b)
                  cell.matrix(s.node_dofs[I][a], s.node_dofs[J][b]) +=
                    P[a][b] * mass;
            }
        }
    }



    template class FlowScratch<2>;
    template class FlowScratch<3>;
    template class ViscoelasticStokesTerm<2>;
    template class ViscoelasticStokesTerm<3>;
    template class InertiaTerm<2>;
    template class InertiaTerm<3>;
    template class SampleWeightTerm<2>;
    template class SampleWeightTerm<3>;
    template class AmbientPlateForcing<2>;
    template class AmbientPlateForcing<3>;
  } // namespace Fluid
} // namespace Spheroid
