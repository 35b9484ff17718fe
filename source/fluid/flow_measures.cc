// The stress and the flow of an accepted fluid state, for the output.

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/utilities.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/hp/q_collection.h>
#include <deal.II/non_matching/quadrature_generator.h>

#include <spheroid/core/embedded_tensors.h>
#include <spheroid/core/von_mises.h>
#include <spheroid/fluid/field_tools.h>
#include <spheroid/fluid/flow_measures.h>
#include <spheroid/fluid/level_set.h>

#include <cmath>

namespace Spheroid
{
  namespace Fluid
  {
    using namespace dealii;

    template <int dim>
    FlowMeasurement<dim>::FlowMeasurement(
      const Mapping<dim>                  &mapping,
      const StokesProblem<dim>            &flow,
      const ScalarSpace<dim>              &scalar_space,
      const TransportedFields<dim>        &fields,
      const FluidLaw<3>                   &law,
      const Geometry::SampleGeometry<dim> &geometry,
      const double                         ambient_viscosity,
      const double                         smoothing_width,
      const MPI_Comm                       comm)
      : mapping(mapping)
      , flow(flow)
      , scalar_space(scalar_space)
      , fields(fields)
      , law(law)
      , geometry(geometry)
      , ambient_viscosity(ambient_viscosity)
      , eps(smoothing_width)
      , comm(comm)
    {}



    template <int dim>
    void
    FlowMeasurement<dim>::pressure_values(const FEValuesBase<dim>   &values,
                                          const std::vector<double> &level_set,
                                          std::vector<double> &pressures) const
    {
      values[FEValuesExtractors::Scalar(dim)].get_function_values(
        flow.solution(), pressures);
      if (!flow.has_pressure_jump())
        return;
      std::vector<double> jump(pressures.size());
      values[FEValuesExtractors::Scalar(dim + 1)].get_function_values(
        flow.solution(), jump);
      for (unsigned int q = 0; q < pressures.size(); ++q)
        if (level_set[q] > 0)
          pressures[q] += jump[q];
    }



    template <int dim>
    SymmetricTensor<2, 3>
    FlowMeasurement<dim>::stress(const Tensor<2, dim>    &velocity_gradient,
                                 const double             hoop_rate,
                                 const double             pressure,
                                 const double             level_set,
                                 const ElasticTensors<3> &tensors) const
    {
      const double                H = smoothed_heaviside(-level_set, eps);
      const SymmetricTensor<2, 3> D =
        symmetrize(embedded<dim>(velocity_gradient, hoop_rate));
      const SymmetricTensor<2, 3> tau =
        H * law.extra_stress(D, tensors) + (1 - H) * 2 * ambient_viscosity * D;
      return tau - pressure * unit_symmetric_tensor<3>();
    }



    template <int dim>
    std::vector<double>
    FlowMeasurement<dim>::cell_von_mises_stress() const
    {
      const FEValuesExtractors::Vector velocity(0);
      const QGauss<dim>                quadrature(3);
      FEValues<dim>                    flow_values(mapping,
                                flow.dof_handler().get_fe(),
                                quadrature,
                                update_values | update_gradients |
                                  update_quadrature_points | update_JxW_values);
      FEValues<dim>                    scalar_values(mapping,
                                  scalar_space.fe(),
                                  quadrature,
                                  update_values);
      const unsigned int               n_q = quadrature.size();
      std::vector<double>              pressures(n_q);
      std::vector<Tensor<2, dim>>      gradients(n_q);
      std::vector<Tensor<1, dim>>      velocities(n_q);
      const bool                axisymmetric = geometry.is_axisymmetric();
      ScalarValuesAtPoints<dim> scalars(n_q, axisymmetric);
      const FlowVector         &solution = flow.solution();
      std::vector<double>       von_mises(
        flow.dof_handler().get_triangulation().n_active_cells(), 0);

      for (const auto &cell : flow.dof_handler().active_cell_iterators())
        if (cell->is_locally_owned())
          {
            flow_values.reinit(cell);
            scalar_values.reinit(
              same_cell<dim>(cell, scalar_space.dof_handler()));
            scalars.evaluate(scalar_values, fields);
            flow_values[velocity].get_function_gradients(solution, gradients);
            flow_values[velocity].get_function_values(solution, velocities);
            pressure_values(flow_values, scalars.level_set, pressures);
            double integral = 0, measure = 0;
            for (unsigned int q = 0; q < n_q; ++q)
              {
                const double hoop_rate =
                  axisymmetric ?
                    velocities[q][0] / flow_values.quadrature_point(q)[0] :
                    0.;
                integral += von_mises_stress(stress(gradients[q],
                                                    hoop_rate,
                                                    pressures[q],
                                                    scalars.level_set[q],
                                                    scalars.tensors(q))) *
                            flow_values.JxW(q);
                measure += flow_values.JxW(q);
              }
            von_mises[cell->active_cell_index()] = integral / measure;
          }
      return von_mises;
    }



    template <int dim>
    SampleFlowMeasures
    FlowMeasurement<dim>::sample_flow() const
    {
      const FEValuesExtractors::Vector velocity(0);
      const FEValuesExtractors::Scalar pressure(dim);
      const QGauss<dim>                quadrature(3);
      FEValues<dim>                    flow_values(mapping,
                                flow.dof_handler().get_fe(),
                                quadrature,
                                update_values | update_quadrature_points |
                                  update_JxW_values);
      FEValues<dim>                    scalar_values(mapping,
                                  scalar_space.fe(),
                                  quadrature,
                                  update_values);
      const unsigned int               n_q = quadrature.size();
      std::vector<double>              pressures(n_q), level_set(n_q);
      std::vector<Tensor<1, dim>>      velocities(n_q);
      const FlowVector                &solution = flow.solution();
      double pressure_integral = 0, measure = 0, speed = 0;
      double velocity_integral = 0, volume = 0;
      for (const auto &cell : flow.dof_handler().active_cell_iterators())
        if (cell->is_locally_owned())
          {
            flow_values.reinit(cell);
            scalar_values.reinit(
              same_cell<dim>(cell, scalar_space.dof_handler()));
            scalar_values.get_function_values(fields.level_set, level_set);
            flow_values[velocity].get_function_values(solution, velocities);
            flow_values[pressure].get_function_values(solution, pressures);
            for (unsigned int q = 0; q < n_q; ++q)
              {
                const double inside = (level_set[q] <= -eps ? 1. : 0.);
                const double JxW =
                  flow_values.JxW(q) *
                  geometry.measure_weight(flow_values.quadrature_point(q));
                pressure_integral += inside * pressures[q] * JxW;
                measure += inside * JxW;
                if (level_set[q] < 0)
                  {
                    speed = std::max(speed, velocities[q].norm());
                    velocity_integral += velocities[q][dim - 1] * JxW;
                    volume += JxW;
                  }
              }
          }
      measure = Utilities::MPI::sum(measure, comm);
      volume  = Utilities::MPI::sum(volume, comm);
      SampleFlowMeasures result;
      if (measure > 0)
        result.mean_pressure =
          Utilities::MPI::sum(pressure_integral, comm) / measure;
      if (volume > 0)
        result.mean_vertical_velocity =
          Utilities::MPI::sum(velocity_integral, comm) / volume;
      result.largest_speed = Utilities::MPI::max(speed, comm);
      return result;
    }



    template <int dim>
    double
    FlowMeasurement<dim>::section_force(const double cell_size) const
    {
      // The paper's eq. 21 integrates n . sigma n over the contact surface.
      // With creeping flow, no body force and no surface tension the upper
      // half of the box is in equilibrium under the plate, the open faces
      // (traction free), the symmetry planes (no shear) and the mid-plane
      // section, so the same force crosses the section x_(dim-1) = 0; there
      // the sample is resolved (at the plate the stress is smeared over the
      // cut cells).  This integrates -sigma_zz over the whole section,
      // sample and ambient medium, with sigma = -p I + tau at the end of
      // the step: an independent check of the plate's reaction.
      // With the sharp indicator (eps = 0) a cut face is integrated over
      // its two parts, each with a Gauss rule of its own, as the Stokes
      // problem integrates the cut cells.
      const FEValuesExtractors::Vector                  velocity(0);
      const QGauss<dim - 1>                             section_quadrature(3);
      const hp::QCollection<1>                          part_rule(QGauss<1>(3));
      NonMatching::DiscreteFaceQuadratureGenerator<dim> face_generator(
        part_rule, scalar_space.dof_handler(), fields.level_set);
      const bool                  sharp        = (eps == 0);
      const bool                  axisymmetric = geometry.is_axisymmetric();
      const FlowVector           &solution     = flow.solution();
      const double                tolerance    = 1e-6 * cell_size;
      const unsigned int          z            = dim - 1;
      std::vector<double>         pressures;
      std::vector<Tensor<2, dim>> gradients;
      std::vector<Tensor<1, dim>> velocities;
      ScalarValuesAtPoints<dim>   scalars(0, axisymmetric);

      // -int sigma_zz over face f of cell with the rule on that face.
      const auto face_force = [&](const auto                &cell,
                                  const unsigned int         f,
                                  const Quadrature<dim - 1> &rule) {
        FEFaceValues<dim>  flow_values(mapping,
                                      flow.dof_handler().get_fe(),
                                      rule,
                                      update_values | update_gradients |
                                        update_quadrature_points |
                                        update_JxW_values);
        FEFaceValues<dim>  scalar_values(mapping,
                                        scalar_space.fe(),
                                        rule,
                                        update_values);
        const unsigned int n_q = rule.size();
        pressures.resize(n_q);
        gradients.resize(n_q);
        velocities.resize(n_q);
        flow_values.reinit(cell, f);
        scalar_values.reinit(same_cell<dim>(cell, scalar_space.dof_handler()),
                             f);
        scalars.evaluate(scalar_values, fields);
        flow_values[velocity].get_function_gradients(solution, gradients);
        flow_values[velocity].get_function_values(solution, velocities);
        pressure_values(flow_values, scalars.level_set, pressures);
        double result = 0;
        for (unsigned int q = 0; q < n_q; ++q)
          {
            const Point<dim> &x = flow_values.quadrature_point(q);
            const double      hoop_rate =
              axisymmetric ? velocities[q][0] / x[0] : 0.;
            result -= stress(gradients[q],
                             hoop_rate,
                             pressures[q],
                             scalars.level_set[q],
                             scalars.tensors(q))[z][z] *
                      flow_values.JxW(q) * geometry.measure_weight(x);
          }
        return result;
      };

      double force = 0;
      for (const auto &cell : flow.dof_handler().active_cell_iterators())
        if (cell->is_locally_owned() && cell->center()[z] > -tolerance)
          for (const unsigned int f : cell->face_indices())
            {
              // Each section face once: from the cell above it.
              const auto face = cell->face(f);
              if (std::abs(face->center()[z]) > tolerance ||
                  std::abs(face->vertex(0)[z] - face->center()[z]) > tolerance)
                continue;
              if (!(sharp && LevelSet<dim>::cuts(
                               same_cell<dim>(cell, scalar_space.dof_handler()),
                               fields.level_set)))
                {
                  force += face_force(cell, f, section_quadrature);
                  continue;
                }
              face_generator.generate(cell, f);
              for (const Quadrature<dim - 1> *part :
                   {&face_generator.get_inside_quadrature(),
                    &face_generator.get_outside_quadrature()})
                if (part->size() > 0)
                  force += face_force(cell, f, *part);
            }
      return geometry.force_factor() * Utilities::MPI::sum(force, comm);
    }



    template class FlowMeasurement<2>;
    template class FlowMeasurement<3>;
  } // namespace Fluid
} // namespace Spheroid
