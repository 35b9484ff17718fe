// The terms of the fluid's momentum balance on the sample's surface (the
// zero level set), on its cut-cell quadrature.

#include <spheroid/fluid/surface_terms.h>

namespace Spheroid
{
  namespace Fluid
  {
    using namespace dealii;

    template <int dim>
    SurfaceTension<dim>::SurfaceTension(const double surface_tension)
      : gamma(surface_tension)
    {}



    template <int dim>
    void
    SurfaceTension<dim>::add(
      const NonMatching::FEImmersedSurfaceValues<dim> &values,
      const Geometry::SampleGeometry<dim>             &geometry,
      const FlowStep<dim>                             &step,
      FlowCellSystem                                  &cell) const
    {
      const FEValuesExtractors::Vector velocity(0);
      const bool                  axisymmetric = geometry.is_axisymmetric();
      const unsigned int          n_dofs       = cell.rhs.size();
      std::vector<Tensor<2, dim>> surface_gradient(n_dofs);
      std::vector<double>         hoop(n_dofs);
      for (const unsigned int q : values.quadrature_point_indices())
        {
          const Point<dim>     &x  = values.quadrature_point(q);
          const Tensor<1, dim> &n  = values.normal_vector(q);
          const double         JxW = values.JxW(q) * geometry.measure_weight(x);
          const Tensor<2, dim> P =
            Tensor<2, dim>(unit_symmetric_tensor<dim>()) - outer_product(n, n);
          for (unsigned int i = 0; i < n_dofs; ++i)
            {
              surface_gradient[i] = values[velocity].gradient(i, q) * P;
              hoop[i] =
                axisymmetric ? values[velocity].value(i, q)[0] / x[0] : 0.;
            }
          for (unsigned int i = 0; i < n_dofs; ++i)
            {
              // P : grad w = trace of the surface gradient (P P = P).
              cell.rhs(i) -=
                gamma * (trace(surface_gradient[i]) + hoop[i]) * JxW;
              for (unsigned int j = 0; j < n_dofs; ++j)
                cell.matrix(i, j) +=
                  step.length * gamma *
                  (scalar_product(surface_gradient[j], surface_gradient[i]) +
                   hoop[j] * hoop[i]) *
                  JxW;
            }
        }
    }



    template <int dim>
    SurfaceContact<dim>::SurfaceContact(const Contact::Friction friction)
      : friction(friction)
    {}



    template <int dim>
    void
    SurfaceContact<dim>::add(
      const NonMatching::FEImmersedSurfaceValues<dim> &values,
      const std::vector<Tensor<1, dim>>               &velocity,
      const Geometry::SampleGeometry<dim>             &geometry,
      const FlowStep<dim>                             &step,
      Contact::ActiveSet<dim>                         &active_set,
      SurfaceContactTally                             &tally,
      FlowCellSystem                                  &cell) const
    {
      const FEValuesExtractors::Vector velocity_part(0);
      const Contact::PlatePair        &plates = step.plates;
      const unsigned int               n_dofs = cell.rhs.size();
      for (const unsigned int q : values.quadrature_point_indices())
        {
          const Point<dim> &x   = values.quadrature_point(q);
          const double      JxW = values.JxW(q) * geometry.measure_weight(x);
          const Point<dim>  y   = x + step.length * velocity[q];
          for (const Contact::RigidPlate &plate : plates.plates)
            {
              const double gap = plate.penetration(y);
              const bool   active =
                active_set.hold(x,
                                plate.side == plates.upper.side ? 0 : 1,
                                gap > 0,
                                step.cell_size);
              if (!active)
                {
                  ++tally.free_points;
                  continue;
                }
              ++tally.active_points;
              const Contact::ContactResponse<dim> response =
                Contact::held_contact_response(
                  plate, y, x, step.surface_penalty, friction);
              tally.forces.add(plate,
                               plates,
                               Contact::plate_load(plate, response) * JxW);
              // t(v) = t(y) + S dt (v - v_now), S the law's stiffness.
              const Tensor<2, dim> K    = -step.length * response.stiffness;
              const Tensor<1, dim> pull = response.traction + K * velocity[q];
              for (unsigned int i = 0; i < n_dofs; ++i)
                {
                  const Tensor<1, dim> phi_i =
                    values[velocity_part].value(i, q);
                  cell.rhs(i) += pull * phi_i * JxW;
                  for (unsigned int j = 0; j < n_dofs; ++j)
                    cell.matrix(i, j) +=
                      (K * values[velocity_part].value(j, q)) * phi_i * JxW;
                }
            }
        }
    }



    template class SurfaceTension<2>;
    template class SurfaceTension<3>;
    template class SurfaceContact<2>;
    template class SurfaceContact<3>;
  } // namespace Fluid
} // namespace Spheroid
