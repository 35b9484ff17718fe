#ifndef spheroid_fluid_indicators_h
#define spheroid_fluid_indicators_h

#include <deal.II/base/numbers.h>
#include <deal.II/base/symmetric_tensor.h>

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
  } // namespace Fluid
} // namespace Spheroid

#endif
