#ifndef spheroid_core_von_mises_h
#define spheroid_core_von_mises_h

#include <deal.II/base/symmetric_tensor.h>

#include <cmath>

namespace Spheroid
{
  /**
   * von Mises stress q = sqrt(3/2 dev(sigma) : dev(sigma)) of a 3D Cauchy
   * stress (both models evaluate their laws in 3D, also in 2D scenes; see
   * embedded_tensors.h).
   */
  inline double
  von_mises_stress(const dealii::SymmetricTensor<2, 3> &sigma)
  {
    const dealii::SymmetricTensor<2, 3> s = dealii::deviator(sigma);
    return std::sqrt(1.5 * (s * s));
  }
} // namespace Spheroid

#endif
