#ifndef spheroid_core_embedded_tensors_h
#define spheroid_core_embedded_tensors_h

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

namespace Spheroid
{
  /**
   * The laws of both models work on 3D tensors.  A 2D scene's tensors are
   * embedded with a third direction that is the out-of-plane one (planar:
   * F_zz = 1, L_zz = 0, A_zz = 1) or, in an axisymmetric scene, the hoop
   * direction (F_thth = r/R, L_thth = v_r/r, A_thth its own field).
   *
   * embedded(): the 3D tensor whose first dim x dim block is @p in_plane
   * and whose [2][2] entry is @p out_of_plane in 2D (ignored in 3D).
   */
  template <int dim>
  dealii::Tensor<2, 3>
  embedded(const dealii::Tensor<2, dim> &in_plane, const double out_of_plane)
  {
    dealii::Tensor<2, 3> t;
    for (unsigned int a = 0; a < dim; ++a)
      for (unsigned int b = 0; b < dim; ++b)
        t[a][b] = in_plane[a][b];
    if (dim == 2)
      t[2][2] = out_of_plane;
    return t;
  }

  /// The same for a symmetric tensor.
  template <int dim>
  dealii::SymmetricTensor<2, 3>
  embedded(const dealii::SymmetricTensor<2, dim> &in_plane,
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

  /// The first dim x dim block of a symmetric 3D tensor.
  template <int dim>
  dealii::SymmetricTensor<2, dim>
  leading_block(const dealii::SymmetricTensor<2, 3> &t)
  {
    dealii::SymmetricTensor<2, dim> block;
    for (unsigned int a = 0; a < dim; ++a)
      for (unsigned int b = a; b < dim; ++b)
        block[a][b] = t[a][b];
    return block;
  }
} // namespace Spheroid

#endif
