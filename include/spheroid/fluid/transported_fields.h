#ifndef spheroid_fluid_transported_fields_h
#define spheroid_fluid_transported_fields_h

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/trilinos_vector.h>

#include <spheroid/fluid/fluid_law.h>
#include <spheroid/fluid/scalar_space.h>

#include <array>
#include <utility>
#include <vector>

namespace Spheroid
{
  namespace Fluid
  {
    /**
     * The fields the fluid transports on its ScalarSpace: the level set phi
     * (the sample is phi < 0) and the components of the elastic tensors A1
     * (maxwell) and B (total).  In an axisymmetric scene the tensors' hoop
     * components are fields of their own (the in-plane ones are the
     * components of a 2D tensor); otherwise the hoop vectors stay at 1.
     *
     * Besides holding them: the tensors' local update at the nodes with the
     * sample's velocity gradient (FluidLaw::updated_tensors), their
     * continuation outside the sample, and their eigenvalue range.
     */
    template <int dim>
    struct TransportedFields
    {
      using Vector = dealii::TrilinosWrappers::MPI::Vector;
      static constexpr unsigned int n_tensor_components =
        dealii::SymmetricTensor<2, dim>::n_independent_components;

      Vector                                  level_set;
      std::array<Vector, n_tensor_components> maxwell; ///< A1
      std::array<Vector, n_tensor_components> total;   ///< B
      Vector                                  maxwell_hoop;
      Vector                                  total_hoop;

      /// Ghosted zero vectors of @p scalar_space.
      void
      reinit(const ScalarSpace<dim> &scalar_space);

      /// A1 = B = I.
      void
      set_tensors_at_rest(const ScalarSpace<dim> &scalar_space);

      /// Every vector, in a fixed order (for transfers between meshes).
      std::vector<Vector *>
      all();

      /// The vectors that a step transports: phi, A1 and B component by
      /// component, then (@p axisymmetric) the two hoop components.
      std::vector<Vector *>
      transported_vectors(const bool axisymmetric);
      std::vector<const Vector *>
      transported_vectors(const bool axisymmetric) const;

      /**
       * The tensors of the step's end from those of @p transported (the
       * step's transport of the last state) and the velocity @p
       * velocity_field (of @p flow_dof_handler, velocity first): each node's
       * tensors are updated with the sample's velocity gradient lumped to
       * that node (over the sample's part of the cut cells with @p
       * cut_cells, else weighted with the smoothed sample indicator of
       * half-width @p eps), so that a node changes by its own step
       * deformation only.
       * Where a node's transported tensors are not positive definite or its
       * gradient would fold the step's deformation, the node takes the
       * lumped projection of the tensors updated at the quadrature points
       * around it; nodes without sample around them are at rest.
       */
      void
      update_tensors(const TransportedFields<dim>  &transported,
                     const FluidLaw<3>             &law,
                     const ScalarSpace<dim>        &scalar_space,
                     const dealii::Mapping<dim>    &mapping,
                     const dealii::DoFHandler<dim> &flow_dof_handler,
                     const FlowVector              &velocity_field,
                     const double                   eps,
                     const bool                     cut_cells,
                     const bool                     axisymmetric,
                     dealii::TimerOutput           &timer);

      /// Every node outside the sample takes the tensors of the nearest
      /// sample node of a cut cell (the mean of several equally near).
      void
      extend_tensors(const ScalarSpace<dim> &scalar_space,
                     const bool              axisymmetric,
                     dealii::TimerOutput    &timer);

      /// Smallest and largest eigenvalue of A1 and B at the nodes inside.
      std::pair<double, double>
      tensor_eigenvalue_range(const ScalarSpace<dim> &scalar_space,
                              const bool              axisymmetric) const;
    };
  } // namespace Fluid
} // namespace Spheroid

#endif
