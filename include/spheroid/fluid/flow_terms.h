#ifndef spheroid_fluid_flow_terms_h
#define spheroid_fluid_flow_terms_h

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <spheroid/contact/plate_contact.h>
#include <spheroid/fluid/field_tools.h>
#include <spheroid/fluid/flow_vector.h>
#include <spheroid/fluid/fluid_law.h>
#include <spheroid/fluid/transported_fields.h>
#include <spheroid/geometry/sample_geometry.h>

#include <array>
#include <memory>
#include <vector>

namespace Spheroid
{
  namespace Fluid
  {
    struct FlowCellSystem;

    /// What one step's Stokes system depends on besides the fields.
    template <int dim>
    struct FlowStep
    {
      Contact::PlatePair plates;              ///< at the step's end
      double             plate_velocity  = 0; ///< of the upper plate [m/s]
      double             length          = 0; ///< dt [s]
      double             ambient_penalty = 0; ///< [Pa s / m^2]
      double             surface_penalty = 0; ///< [Pa / m]
      double             smoothing_width = 0; ///< eps of the indicators [m]
      double             cell_size       = 0; ///< smallest cell edge [m]
    };

    /**
     * The values every bulk term of the momentum balance needs at one
     * quadrature point of one cell: the velocity and pressure shape
     * functions (the velocity's as node values N_I of the scalar Q2 element:
     * the shape function of node I and component a is N_I e_a), the sample
     * indicator H and the transported tensors.  One object serves all terms
     * of a cell, so each value is computed once.
     */
    template <int dim>
    class FlowScratch
    {
    public:
      FlowScratch(const dealii::Mapping<dim>          &mapping,
                  const dealii::FESystem<dim>         &flow_fe,
                  const dealii::FiniteElement<dim>    &scalar_fe,
                  const dealii::Quadrature<dim>       &quadrature,
                  const Geometry::SampleGeometry<dim> &geometry,
                  const bool                           with_old_velocity);

      /// Evaluates the fields at the cell's quadrature points, on a cell of
      /// the flow's and the scalars' DoFHandlers (the same mesh cell).  With
      /// an @p indicator in [0, 1] every point takes that value of H (a cell
      /// the surface does not cut); without, H is the smoothed indicator.
      void
      reinit(
        const typename dealii::DoFHandler<dim>::active_cell_iterator &flow_cell,
        const typename dealii::DoFHandler<dim>::active_cell_iterator
                                     &scalar_cell,
        const TransportedFields<dim> &transported,
        const FlowVector             &old_flow,
        const double                  indicator = -1);

      /// The same on one side of a cut cell: the points of @p part (the
      /// cell's inside or outside quadrature), all with H = @p indicator.
      /// With @p jump_active the flow's pressure jump (component dim + 1)
      /// adds to the pressure on the ambient side (H = 0); elsewhere its
      /// shape functions count as zero.
      void
      reinit(
        const typename dealii::DoFHandler<dim>::active_cell_iterator &flow_cell,
        const typename dealii::DoFHandler<dim>::active_cell_iterator
                                      &scalar_cell,
        const TransportedFields<dim>  &transported,
        const FlowVector              &old_flow,
        const dealii::Quadrature<dim> &part,
        const double                   indicator,
        const bool                     jump_active);

      /// Makes quadrature point @p q the current one; @p eps is the
      /// smoothed indicator's half-width.
      void
      select_point(const unsigned int q, const double eps);

      unsigned int
      n_points() const
      {
        return flow_values->n_quadrature_points;
      }

      /// Holds the pressure jump's DoFs of a cell where the jump is not
      /// active at zero (nothing else couples them there): @p scale on
      /// their diagonal.
      void
      pin_pressure_jump(FlowCellSystem &cell, const double scale) const;

      const Geometry::SampleGeometry<dim> &geometry;
      const bool                           axisymmetric;
      ScalarValuesAtPoints<dim>            scalars;
      /// Local index of the shape function of node I and component a.
      std::vector<std::array<unsigned int, dim>> node_dofs;
      /// The pressure's DoFs, the jump's (if any) among them.
      std::vector<unsigned int> pressure_dofs;

      // At the current point:
      unsigned int                        q = 0;
      dealii::Point<dim>                  x;
      double                              JxW = 0; ///< with 2 pi r
      double                              H   = 0; ///< sample indicator
      std::vector<double>                 N;       ///< node values
      std::vector<dealii::Tensor<1, dim>> g;       ///< their gradients
      std::vector<double>                 hoop;    ///< N_I / r, axisymmetric
      std::vector<double>                 psi;     ///< pressure shapes
      /// The velocity of t_n at the cell's points (with inertia).
      std::vector<dealii::Tensor<1, dim>> old_velocity;

    private:
      /// Makes @p flow and @p scalar the values in use, reinitialised on
      /// the cell, and evaluates the fields at their points.
      void
      use_values(
        dealii::FEValues<dim>                                        &flow,
        dealii::FEValues<dim>                                        &scalar,
        const typename dealii::DoFHandler<dim>::active_cell_iterator &flow_cell,
        const typename dealii::DoFHandler<dim>::active_cell_iterator
                                     &scalar_cell,
        const TransportedFields<dim> &transported,
        const FlowVector             &old_flow);

      const dealii::Mapping<dim>       &mapping;
      const dealii::FESystem<dim>      &flow_fe;
      const dealii::FiniteElement<dim> &scalar_fe;
      /// On the cell's own quadrature.
      dealii::FEValues<dim> cell_flow_values, cell_scalar_values;
      /// On the part of a cut cell last selected.
      std::unique_ptr<dealii::FEValues<dim>> part_flow_values,
        part_scalar_values;
      /// The values in use: the cell's or the part's.
      dealii::FEValues<dim> *flow_values, *scalar_values;
      /// H of every point, or negative for the smoothed indicator.
      double fixed_indicator = -1;
      /// Whether each of pressure_dofs belongs to the jump, and the factor
      /// of the jump's shape functions on the current part.
      std::vector<bool> is_jump_dof;
      double            jump_factor = 0;
      bool              with_old_velocity;
    };

    /// One cell's share of the system.
    struct FlowCellSystem
    {
      explicit FlowCellSystem(const unsigned int n_dofs)
        : matrix(n_dofs, n_dofs)
        , rhs(n_dofs)
        , dof_indices(n_dofs)
      {}

      void
      clear()
      {
        matrix = 0;
        rhs    = 0;
      }

      dealii::FullMatrix<double>                   matrix;
      dealii::Vector<double>                       rhs;
      std::vector<dealii::types::global_dof_index> dof_indices;
    };

    /// A term of the momentum balance integrated over the cells.
    template <int dim>
    class FlowTerm
    {
    public:
      virtual ~FlowTerm() = default;

      /// Adds the term at the scratch's current point.
      virtual void
      add(const FlowScratch<dim> &scratch,
          const FlowStep<dim>    &step,
          FlowCellSystem         &cell) const = 0;
    };

    /**
     * Viscous and elastic stress with the pressure:
     *   int 2 eta D(v) : D(w) + H (L Q + Q L^T) : D(w) - p div w
     *     = - int H tau_start : D(w),   - int q div v = 0,
     * with eta = H eta_s + (1 - H) eta_ambient and (tau_start, Q) the
     * law's stress predictor.  Axisymmetric, the hoop rate v_r / r enters
     * D, div and L.
     */
    template <int dim>
    class ViscoelasticStokesTerm : public FlowTerm<dim>
    {
    public:
      ViscoelasticStokesTerm(const FluidLaw<3> &law,
                             const double       ambient_viscosity);
      void
      add(const FlowScratch<dim> &scratch,
          const FlowStep<dim>    &step,
          FlowCellSystem         &cell) const override;

    private:
      const FluidLaw<3> &law;
      const double       ambient_viscosity;
    };

    /// rho ((v - v_n) / dt + v_n . grad v), rho blended by H.
    template <int dim>
    class InertiaTerm : public FlowTerm<dim>
    {
    public:
      InertiaTerm(const double sample_density, const double ambient_density);
      void
      add(const FlowScratch<dim> &scratch,
          const FlowStep<dim>    &step,
          FlowCellSystem         &cell) const override;

    private:
      const double sample_density, ambient_density;
    };

    /// The sample's weight less its buoyancy (the ambient medium's
    /// hydrostatic pressure is left out of p).
    template <int dim>
    class SampleWeightTerm : public FlowTerm<dim>
    {
    public:
      explicit SampleWeightTerm(const double weight_density);
      void
      add(const FlowScratch<dim> &scratch,
          const FlowStep<dim>    &step,
          FlowCellSystem         &cell) const override;

    private:
      const double weight_density; ///< [N / m^3]
    };

    /**
     * The plates' hold on the ambient medium: in each plate's region a
     * penalty forcing P_k (v - v_k) drives the medium to the plate's
     * velocity (its normal component; with sticking all of it), acting
     * only clear of the sample's smoothed surface, so that it neither
     * holds the sample back tangentially nor pulls it when the plate
     * retracts.  The sample meets the plates on its surface
     * (SurfaceContact).
     */
    template <int dim>
    class AmbientPlateForcing : public FlowTerm<dim>
    {
    public:
      explicit AmbientPlateForcing(const Contact::Friction friction);

      /// P_k at @p x for each plate k (zero outside its region and near the
      /// sample; @p level_set is phi at x).
      std::vector<dealii::Tensor<2, dim>>
      forcing(const dealii::Point<dim> &x,
              const double              level_set,
              const FlowStep<dim>      &step) const;

      /// The velocity of plate @p k of the step.
      static dealii::Tensor<1, dim>
      plate_velocity(const FlowStep<dim> &step, const unsigned int k);

      void
      add(const FlowScratch<dim> &scratch,
          const FlowStep<dim>    &step,
          FlowCellSystem         &cell) const override;

    private:
      const bool sticking;
    };
  } // namespace Fluid
} // namespace Spheroid

#endif
