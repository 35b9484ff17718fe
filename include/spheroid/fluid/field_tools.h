#ifndef spheroid_fluid_field_tools_h
#define spheroid_fluid_field_tools_h

#include <deal.II/base/numbers.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_values.h>

#include <spheroid/core/embedded_tensors.h>
#include <spheroid/fluid/fluid_law.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace Spheroid
{
  namespace Fluid
  {
    /// Smoothed Heaviside of @p s over the half-width @p eps: 0 below -eps,
    /// 1 above eps, C1 in between (the sample indicator is this of -phi).
    inline double
    smoothed_heaviside(const double s, const double eps)
    {
      if (s <= -eps)
        return 0;
      if (s >= eps)
        return 1;
      return 0.5 *
             (1 + s / eps +
              std::sin(dealii::numbers::PI * s / eps) / dealii::numbers::PI);
    }

    /// Its derivative, a smoothed delta function.
    inline double
    smoothed_delta(const double s, const double eps)
    {
      if (std::abs(s) >= eps)
        return 0;
      return 0.5 / eps * (1 + std::cos(dealii::numbers::PI * s / eps));
    }

    /// The symmetric tensor at quadrature point @p q from the values of its
    /// independent components (deal.II's unrolled order).
    template <int dim>
    dealii::SymmetricTensor<2, dim>
    tensor_at(
      const std::array<
        std::vector<double>,
        dealii::SymmetricTensor<2, dim>::n_independent_components> &values,
      const unsigned int                                            q)
    {
      dealii::SymmetricTensor<2, dim> t;
      for (unsigned int c = 0; c < t.n_independent_components; ++c)
        t[dealii::SymmetricTensor<2, dim>::unrolled_to_component_indices(c)] =
          values[c][q];
      return t;
    }

    /// Smallest and largest value of the Q1 field @p level_set at the
    /// vertices of @p cell: its zero level set cuts the cell if the first is
    /// negative and the second positive.
    template <int dim, class VectorType>
    std::pair<double, double>
    vertex_range(
      const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
      const VectorType                                             &level_set)
    {
      double lowest  = std::numeric_limits<double>::max();
      double highest = std::numeric_limits<double>::lowest();
      for (const unsigned int v : cell->vertex_indices())
        {
          const double phi = level_set(cell->vertex_dof_index(v, 0));
          lowest           = std::min(lowest, phi);
          highest          = std::max(highest, phi);
        }
      return {lowest, highest};
    }

    /// The cell of @p other (on the same mesh) that is @p cell.
    template <int dim>
    typename dealii::DoFHandler<dim>::active_cell_iterator
    same_cell(
      const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
      const dealii::DoFHandler<dim>                                &other)
    {
      return typename dealii::DoFHandler<dim>::active_cell_iterator(
        &cell->get_triangulation(), cell->level(), cell->index(), &other);
    }

    /**
     * Level set and tensor components at the quadrature points of a cell.
     * The tensors come out three-dimensional: in 2D their third direction is
     * the out-of-plane one (components 1 in planar flow, where nothing
     * stretches it) or, in an axisymmetric scene, the hoop direction, whose
     * components the fields carry separately.
     */
    template <int dim>
    struct ScalarValuesAtPoints
    {
      static constexpr unsigned int n_components =
        dealii::SymmetricTensor<2, dim>::n_independent_components;

      ScalarValuesAtPoints(const unsigned int n_points, const bool with_hoop)
        : with_hoop(with_hoop)
      {
        resize(n_points);
      }

      void
      resize(const unsigned int n_points)
      {
        level_set.resize(n_points);
        maxwell_hoop.assign(n_points, 1.);
        total_hoop.assign(n_points, 1.);
        for (unsigned int c = 0; c < n_components; ++c)
          {
            maxwell[c].resize(n_points);
            total[c].resize(n_points);
          }
      }

      /// Fills the values from @p fields (anything with level_set,
      /// maxwell[c], total[c], maxwell_hoop and total_hoop) with @p values
      /// reinitialised on the cell (its points as many as these).
      template <class Fields>
      void
      evaluate(const dealii::FEValuesBase<dim> &values, const Fields &fields)
      {
        if (values.n_quadrature_points != level_set.size())
          resize(values.n_quadrature_points);
        values.get_function_values(fields.level_set, level_set);
        for (unsigned int c = 0; c < n_components; ++c)
          {
            values.get_function_values(fields.maxwell[c], maxwell[c]);
            values.get_function_values(fields.total[c], total[c]);
          }
        if (with_hoop)
          {
            values.get_function_values(fields.maxwell_hoop, maxwell_hoop);
            values.get_function_values(fields.total_hoop, total_hoop);
          }
      }

      /// A1 and B at point @p q, in 3D.
      ElasticTensors<3>
      tensors(const unsigned int q) const
      {
        return {embedded<dim>(tensor_at<dim>(maxwell, q), maxwell_hoop[q]),
                embedded<dim>(tensor_at<dim>(total, q), total_hoop[q])};
      }

      bool                                          with_hoop;
      std::vector<double>                           level_set;
      std::array<std::vector<double>, n_components> maxwell;
      std::array<std::vector<double>, n_components> total;
      std::vector<double>                           maxwell_hoop;
      std::vector<double>                           total_hoop;
    };
  } // namespace Fluid
} // namespace Spheroid

#endif
