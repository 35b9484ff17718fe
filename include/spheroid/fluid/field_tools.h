#ifndef spheroid_fluid_field_tools_h
#define spheroid_fluid_field_tools_h

#include <deal.II/base/numbers.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_values.h>

#include <spheroid/fluid/fluid_law.h>

#include <array>
#include <cmath>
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

    /// The 3D tensor whose first dim x dim block has the components
    /// @p in_plane (deal.II's unrolled order) and whose [2][2] entry in 2D is
    /// @p out_of_plane (1 in planar flow, the hoop component when
    /// axisymmetric).
    template <int dim>
    dealii::SymmetricTensor<2, 3>
    embedded_tensor(const dealii::SymmetricTensor<2, dim> &in_plane,
                    const double                           out_of_plane)
    {
      dealii::SymmetricTensor<2, 3> t;
      for (unsigned int a = 0; a < dim; ++a)
        for (unsigned int b = a; b < dim; ++b)
          t[a][b] = in_plane[a][b];
      if (dim == 2)
        t[2][2] = out_of_plane;
      return t;
    }

    /// The first dim x dim block of a 3D tensor.
    template <int dim, class Tensor3>
    dealii::SymmetricTensor<2, dim>
    leading_block(const Tensor3 &t)
    {
      dealii::SymmetricTensor<2, dim> block;
      for (unsigned int a = 0; a < dim; ++a)
        for (unsigned int b = a; b < dim; ++b)
          block[a][b] = t[a][b];
      return block;
    }

    /// The 3D velocity gradient of a dim-dimensional one; in 2D its [2][2]
    /// entry is @p hoop_rate (v_r / r when axisymmetric, 0 in planar flow).
    template <int dim>
    dealii::Tensor<2, 3>
    embedded_velocity_gradient(const dealii::Tensor<2, dim> &L,
                               const double                  hoop_rate)
    {
      dealii::Tensor<2, 3> L_3d;
      for (unsigned int a = 0; a < dim; ++a)
        for (unsigned int b = 0; b < dim; ++b)
          L_3d[a][b] = L[a][b];
      if (dim == 2)
        L_3d[2][2] = hoop_rate;
      return L_3d;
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
        , level_set(n_points)
        , maxwell_hoop(n_points, 1.)
        , total_hoop(n_points, 1.)
      {
        for (unsigned int c = 0; c < n_components; ++c)
          {
            maxwell[c].resize(n_points);
            total[c].resize(n_points);
          }
      }

      /// Fills the values from @p fields (anything with level_set,
      /// maxwell[c], total[c], maxwell_hoop and total_hoop) with @p values
      /// reinitialised on the cell.
      template <class Fields>
      void
      evaluate(const dealii::FEValues<dim> &values, const Fields &fields)
      {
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
        return {embedded_tensor<dim>(tensor_at<dim>(maxwell, q),
                                     maxwell_hoop[q]),
                embedded_tensor<dim>(tensor_at<dim>(total, q), total_hoop[q])};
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
