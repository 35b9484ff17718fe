#ifndef spheroid_fluid_flow_measures_h
#define spheroid_fluid_flow_measures_h

#include <deal.II/fe/mapping.h>

#include <spheroid/fluid/fluid_law.h>
#include <spheroid/fluid/scalar_space.h>
#include <spheroid/fluid/stokes_problem.h>
#include <spheroid/fluid/transported_fields.h>
#include <spheroid/geometry/sample_geometry.h>

#include <vector>

namespace Spheroid
{
  namespace Fluid
  {
    /// The flow inside the sample.
    struct SampleFlowMeasures
    {
      double mean_pressure          = 0; ///< [Pa]
      double largest_speed          = 0; ///< [m/s]
      double mean_vertical_velocity = 0; ///< [m/s]
    };

    /**
     * The stress and the flow of an accepted fluid state, for the output:
     * the flow of a StokesProblem with the fields it was solved for.
     */
    template <int dim>
    class FlowMeasurement
    {
    public:
      FlowMeasurement(const dealii::Mapping<dim>          &mapping,
                      const StokesProblem<dim>            &flow,
                      const ScalarSpace<dim>              &scalar_space,
                      const TransportedFields<dim>        &fields,
                      const FluidLaw<3>                   &law,
                      const Geometry::SampleGeometry<dim> &geometry,
                      const double                         ambient_viscosity,
                      const double                         smoothing_width,
                      const MPI_Comm                       comm);

      /// The von Mises stress of -p I + tau averaged over each locally owned
      /// cell, by active cell index (0 elsewhere).
      std::vector<double>
      cell_von_mises_stress() const;

      /// Mean pressure of the sample clear of its smoothed surface (phi <=
      /// -eps, where the pressure has ramped down to the ambient one), its
      /// largest speed and its mean vertical velocity (both over phi < 0).
      SampleFlowMeasures
      sample_flow() const;

      /// The paper's eq. 21 on the mid-plane: -int sigma_zz over the
      /// section x_(dim-1) = 0 of the whole box, sigma = -p I + tau.
      double
      section_force(const double cell_size) const;

    private:
      /// The pressure at the points of @p values (reinitialised on a cell
      /// or face), the jump added on the ambient side (@p level_set > 0).
      void
      pressure_values(const dealii::FEValuesBase<dim> &values,
                      const std::vector<double>       &level_set,
                      std::vector<double>             &pressures) const;

      /// The Cauchy stress in 3D at a point (planar flow: tau_33 = 0).
      dealii::SymmetricTensor<2, 3>
      stress(const dealii::Tensor<2, dim> &velocity_gradient,
             const double                  hoop_rate,
             const double                  pressure,
             const double                  level_set,
             const ElasticTensors<3>      &tensors) const;

      const dealii::Mapping<dim>          &mapping;
      const StokesProblem<dim>            &flow;
      const ScalarSpace<dim>              &scalar_space;
      const TransportedFields<dim>        &fields;
      const FluidLaw<3>                   &law;
      const Geometry::SampleGeometry<dim> &geometry;
      const double                         ambient_viscosity;
      const double                         eps;
      const MPI_Comm                       comm;
    };
  } // namespace Fluid
} // namespace Spheroid

#endif
