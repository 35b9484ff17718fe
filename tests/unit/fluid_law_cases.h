// The material and the flows shared by the unit tests of the fluid law.
#ifndef spheroid_tests_unit_fluid_law_cases_h
#define spheroid_tests_unit_fluid_law_cases_h

#include <deal.II/base/tensor.h>

#include <spheroid/core/material_parameters.h>

#include <limits>

namespace UnitTest
{
  /// The paper's material (E0 = 9 kPa, beta = 0.2) with the given alpha,
  /// lambda1 and remodelling time.
  inline Spheroid::MaterialParameters
  paper_material(
    const double alpha            = 0.2,
    const double relaxation_time  = 10,
    const double remodelling_time = std::numeric_limits<double>::infinity())
  {
    Spheroid::MaterialParameters material;
    material.youngs_modulus   = 9e3;
    material.poissons_ratio   = 0.5;
    material.alpha            = alpha;
    material.beta             = 0.2;
    material.relaxation_time  = relaxation_time;
    material.remodelling_time = remodelling_time;
    return material;
  }

  /// The velocity gradient of an isochoric extension at @p rate along x.
  template <int dim>
  dealii::Tensor<2, dim>
  extension(const double rate)
  {
    dealii::Tensor<2, dim> L;
    L[0][0] = rate;
    for (unsigned int d = 1; d < dim; ++d)
      L[d][d] = -rate / (dim - 1);
    return L;
  }
} // namespace UnitTest

#endif
