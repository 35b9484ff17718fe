#ifndef spheroid_core_von_mises_h
#define spheroid_core_von_mises_h

#include <deal.II/base/symmetric_tensor.h>

#include <cmath>

namespace Spheroid
{
  /**
   * von Mises stress q = sqrt(3/2 dev(sigma) : dev(sigma)) of a Cauchy stress
   * given in dim dimensions; in 2D (plane strain or planar flow) the
   * out-of-plane normal stress is @p out_of_plane_stress.
   */
  template <int dim>
  double
  von_mises_stress(const dealii::SymmetricTensor<2, dim> &sigma,
                   const double                           out_of_plane_stress)
  {
    dealii::SymmetricTensor<2, 3> sigma_3d;
    for (unsigned int a = 0; a < dim; ++a)
      for (unsigned int b = a; b < dim; ++b)
        sigma_3d[a][b] = sigma[a][b];
    if (dim == 2)
      sigma_3d[2][2] = out_of_plane_stress;
    const dealii::SymmetricTensor<2, 3> s = dealii::deviator(sigma_3d);
    return std::sqrt(1.5 * (s * s));
  }
} // namespace Spheroid

#endif
