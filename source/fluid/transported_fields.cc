// The fields that the fluid transports: the level set and the elastic
// tensors, with the tensors' local update, their continuation outside the
// sample and their eigenvalues.
//
// The continuation:
// The tensors are fields on the whole box, but only the sample's values
// mean anything.  If the ambient nodes kept the tensors at rest, the fields
// would jump at the surface, and the transport would carry that jump with
// the moving surface and smear it, a little every step, into the sample.
// So after each step every node outside the sample takes the tensors of the
// nearest sample node of a cut cell: a constant continuation along the
// surface's normal, as level-set methods do for the velocity.

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/hp/q_collection.h>
#include <deal.II/non_matching/quadrature_generator.h>
#include <deal.II/numerics/rtree.h>

#include <spheroid/core/embedded_tensors.h>
#include <spheroid/fluid/field_tools.h>
#include <spheroid/fluid/transported_fields.h>

#include <algorithm>
#include <limits>
#include <map>

namespace Spheroid
{
  namespace Fluid
  {
    using namespace dealii;

    namespace
    {
      /// Sylvester's criterion: all leading principal minors positive.
      bool
      is_positive_definite(const SymmetricTensor<2, 3> &t)
      {
        return t[0][0] > 0 && t[0][0] * t[1][1] - t[0][1] * t[0][1] > 0 &&
               determinant(t) > 0;
      }
    } // namespace



    template <int dim>
    void
    TransportedFields<dim>::reinit(const ScalarSpace<dim> &scalar_space)
    {
      for (Vector *v : all())
        *v = scalar_space.ghosted_vector();
    }



    template <int dim>
    void
    TransportedFields<dim>::set_tensors_at_rest(
      const ScalarSpace<dim> &scalar_space)
    {
      // A1 = B = I: diagonal components 1, the others 0; the hoop
      // components (used in axisymmetric scenes only) 1.
      Vector owned = scalar_space.owned_vector();
      for (unsigned int c = 0; c < n_tensor_components; ++c)
        {
          const auto index =
            SymmetricTensor<2, dim>::unrolled_to_component_indices(c);
          owned      = (index[0] == index[1] ? 1. : 0.);
          maxwell[c] = owned;
          total[c]   = owned;
        }
      owned        = 1.;
      maxwell_hoop = owned;
      total_hoop   = owned;
    }



    template <int dim>
    std::vector<typename TransportedFields<dim>::Vector *>
    TransportedFields<dim>::all()
    {
      std::vector<Vector *> vectors = {&level_set, &maxwell_hoop, &total_hoop};
      for (unsigned int c = 0; c < n_tensor_components; ++c)
        {
          vectors.push_back(&maxwell[c]);
          vectors.push_back(&total[c]);
        }
      return vectors;
    }



    namespace
    {
      /// The transported vectors of @p fields (const or not), in order.
      template <class Fields, class Pointer>
      std::vector<Pointer>
      transported_list(Fields &fields, const bool axisymmetric)
      {
        std::vector<Pointer> vectors = {&fields.level_set};
        for (unsigned int c = 0; c < Fields::n_tensor_components; ++c)
          {
            vectors.push_back(&fields.maxwell[c]);
            vectors.push_back(&fields.total[c]);
          }
        if (axisymmetric)
          {
            vectors.push_back(&fields.maxwell_hoop);
            vectors.push_back(&fields.total_hoop);
          }
        return vectors;
      }
    } // namespace



    template <int dim>
    std::vector<typename TransportedFields<dim>::Vector *>
    TransportedFields<dim>::transported_vectors(const bool axisymmetric)
    {
      return transported_list<TransportedFields<dim>, Vector *>(*this,
                                                                axisymmetric);
    }



    template <int dim>
    std::vector<const typename TransportedFields<dim>::Vector *>
    TransportedFields<dim>::transported_vectors(const bool axisymmetric) const
    {
      return transported_list<const TransportedFields<dim>, const Vector *>(
        *this, axisymmetric);
    }



    template <int dim>
    void
    TransportedFields<dim>::update_tensors(
      const TransportedFields<dim> &transported,
      const FluidLaw<3>            &law,
      const ScalarSpace<dim>       &scalar_space,
      const Mapping<dim>           &mapping,
      const DoFHandler<dim>        &flow_dof_handler,
      const FlowVector             &velocity_field,
      const double                  eps,
      const bool                    cut_cells,
      const bool                    axisymmetric,
      TimerOutput                  &timer)
    {
      TimerOutput::Scope               scope(timer, "tensor update");
      const FEValuesExtractors::Vector velocity(0);
      // Each node's tensors are updated with the sample's velocity gradient
      // lumped to that node (its H-weighted mean over the cells around the
      // node): a node changes by its own step deformation only, so nothing
      // is averaged from step to step (a projection from the quadrature
      // points would smooth the tensors once a step and spread the surface's
      // deficit into the sample).
      // Where a node's transported tensors are not positive definite (SUPG
      // overshoots at a surface that leaves a plate) or its gradient would
      // fold the step's deformation, the node takes the lumped projection
      // of the tensors updated at the quadrature points around it: a
      // positive-weighted mean of positive definite tensors.
      const QGauss<dim>  nodal_quadrature(2);
      FEValues<dim>      scalar_values(mapping,
                                  scalar_space.fe(),
                                  nodal_quadrature,
                                  update_values | update_JxW_values);
      FEValues<dim>      flow_values(mapping,
                                flow_dof_handler.get_fe(),
                                nodal_quadrature,
                                update_values | update_gradients |
                                  update_quadrature_points);
      const unsigned int n_q    = nodal_quadrature.size();
      const unsigned int n_dofs = scalar_space.fe().n_dofs_per_cell();
      std::vector<types::global_dof_index> dof_indices(n_dofs);
      std::vector<Tensor<2, dim>>          L(n_q);
      std::vector<Tensor<1, dim>>          v(n_q);
      ScalarValuesAtPoints<dim>            scalars(n_q, axisymmetric);

      // Sums over the cells around each node, writable on ghost nodes too.
      const MPI_Comm comm     = scalar_space.dof_handler().get_communicator();
      const auto     node_sum = [&]() {
        Vector sum;
        sum.reinit(scalar_space.owned(), scalar_space.relevant(), comm, true);
        return sum;
      };
      Vector weight = node_sum(), support = node_sum();
      // The in-plane components, then (axisymmetric) the hoop ones.
      const unsigned int n_stored =
        n_tensor_components + (axisymmetric ? 1 : 0);
      std::vector<Vector> A_sum(n_stored), B_sum(n_stored);
      for (unsigned int c = 0; c < n_stored; ++c)
        {
          A_sum[c] = node_sum();
          B_sum[c] = node_sum();
        }
      // The 3D velocity gradient, component (a, b) at 3 a + b.
      std::vector<Vector> L_sum(9);
      for (Vector &sum : L_sum)
        sum = node_sum();
      const auto stored_index = [](const unsigned int c) {
        return c < n_tensor_components ?
                 SymmetricTensor<2, dim>::unrolled_to_component_indices(c) :
                 TableIndices<2>(2, 2);
      };

      // The sample's part of a cut cell, with cut-cell integration.
      const hp::QCollection<1>                      part_rule(QGauss<1>(2));
      NonMatching::DiscreteQuadratureGenerator<dim> cut_generator(
        part_rule, scalar_space.dof_handler(), transported.level_set);

      // Adds the sample's share at the points of @p s_values and
      // @p f_values, reinitialised on the cell, each point with the
      // indicator H(q).
      const auto add_sample_share = [&](const FEValues<dim> &s_values,
                                        const FEValues<dim> &f_values,
                                        const auto          &H_at) {
        const unsigned int n_points = s_values.n_quadrature_points;
        L.resize(n_points);
        v.resize(n_points);
        f_values[velocity].get_function_gradients(velocity_field, L);
        f_values[velocity].get_function_values(velocity_field, v);
        scalars.evaluate(s_values, transported);
        for (unsigned int q = 0; q < n_points; ++q)
          {
            // Only sample material updates the tensors: the ambient
            // medium's velocity gradients (large where it is squeezed out of
            // a narrow gap) must not leak into the nodes on the sample's
            // surface.
            const double H = H_at(q);
            const double hoop_rate =
              axisymmetric ? v[q][0] / f_values.quadrature_point(q)[0] : 0.;
            const Tensor<2, 3> L_3d = embedded<dim>(L[q], hoop_rate);
            if (H == 0 || !law.admissible(L_3d))
              continue;
            const ElasticTensors<3> tensors =
              law.updated_tensors(scalars.tensors(q), L_3d);
            for (unsigned int i = 0; i < n_dofs; ++i)
              {
                const double w =
                  H * s_values.shape_value(i, q) * s_values.JxW(q);
                weight(dof_indices[i]) += w;
                for (unsigned int c = 0; c < n_stored; ++c)
                  {
                    const auto index = stored_index(c);
                    A_sum[c](dof_indices[i]) += w * tensors.maxwell[index];
                    B_sum[c](dof_indices[i]) += w * tensors.total[index];
                  }
                for (unsigned int a = 0; a < 3; ++a)
                  for (unsigned int b = 0; b < 3; ++b)
                    L_sum[3 * a + b](dof_indices[i]) += w * L_3d[a][b];
              }
          }
      };

      for (const auto &cell :
           scalar_space.dof_handler().active_cell_iterators())
        if (cell->is_locally_owned())
          {
            scalar_values.reinit(cell);
            const auto flow_cell = same_cell<dim>(cell, flow_dof_handler);
            flow_values.reinit(flow_cell);
            cell->get_dof_indices(dof_indices);
            for (unsigned int q = 0; q < n_q; ++q)
              for (unsigned int i = 0; i < n_dofs; ++i)
                support(dof_indices[i]) +=
                  scalar_values.shape_value(i, q) * scalar_values.JxW(q);

            if (!cut_cells)
              {
                // (H_at reads the level set that add_sample_share evaluates.)
                add_sample_share(
                  scalar_values, flow_values, [&](const unsigned int q) {
                    return smoothed_heaviside(-scalars.level_set[q], eps);
                  });
                continue;
              }
            const auto [lowest, highest] =
              vertex_range<dim>(cell, transported.level_set);
            if (!(lowest < 0))
              continue;
            if (highest < 0)
              {
                add_sample_share(scalar_values,
                                 flow_values,
                                 [](const unsigned int) { return 1.; });
                continue;
              }
            cut_generator.generate(cell);
            const Quadrature<dim> &inside =
              cut_generator.get_inside_quadrature();
            if (inside.size() == 0)
              continue;
            FEValues<dim> inside_scalar_values(mapping,
                                               scalar_space.fe(),
                                               inside,
                                               update_values |
                                                 update_JxW_values);
            FEValues<dim> inside_flow_values(mapping,
                                             flow_dof_handler.get_fe(),
                                             inside,
                                             update_values | update_gradients |
                                               update_quadrature_points);
            inside_scalar_values.reinit(cell);
            inside_flow_values.reinit(flow_cell);
            add_sample_share(inside_scalar_values,
                             inside_flow_values,
                             [](const unsigned int) { return 1.; });
          }
      weight.compress(VectorOperation::add);
      support.compress(VectorOperation::add);
      for (unsigned int c = 0; c < n_stored; ++c)
        {
          A_sum[c].compress(VectorOperation::add);
          B_sum[c].compress(VectorOperation::add);
        }
      for (Vector &sum : L_sum)
        sum.compress(VectorOperation::add);

      std::vector<Vector> A(n_stored), B(n_stored);
      for (unsigned int c = 0; c < n_stored; ++c)
        {
          A[c].reinit(scalar_space.owned(), comm);
          B[c].reinit(scalar_space.owned(), comm);
        }
      for (const types::global_dof_index i : scalar_space.owned())
        {
          // Nodes without sample material around them keep the tensors at
          // rest.
          ElasticTensors<3> tensors = ElasticTensors<3>::identity();
          if (weight(i) > 0)
            {
              SymmetricTensor<2, dim> maxwell, total;
              for (unsigned int c = 0; c < n_tensor_components; ++c)
                {
                  maxwell[stored_index(c)] = transported.maxwell[c](i);
                  total[stored_index(c)]   = transported.total[c](i);
                }
              const ElasticTensors<3> transported_here{
                embedded<dim>(maxwell,
                              axisymmetric ? transported.maxwell_hoop(i) : 1.),
                embedded<dim>(total,
                              axisymmetric ? transported.total_hoop(i) : 1.)};
              Tensor<2, 3> L_node;
              for (unsigned int a = 0; a < 3; ++a)
                for (unsigned int b = 0; b < 3; ++b)
                  L_node[a][b] = L_sum[3 * a + b](i) / weight(i);
              if (weight(i) >= 0.5 * support(i) &&
                  is_positive_definite(transported_here.maxwell) &&
                  is_positive_definite(transported_here.total) &&
                  law.admissible(L_node))
                tensors = law.updated_tensors(transported_here, L_node);
              else
                for (unsigned int c = 0; c < n_stored; ++c)
                  {
                    tensors.maxwell[stored_index(c)] = A_sum[c](i) / weight(i);
                    tensors.total[stored_index(c)]   = B_sum[c](i) / weight(i);
                  }
            }
          for (unsigned int c = 0; c < n_stored; ++c)
            {
              A[c](i) = tensors.maxwell[stored_index(c)];
              B[c](i) = tensors.total[stored_index(c)];
            }
        }
      for (unsigned int c = 0; c < n_stored; ++c)
        {
          A[c].compress(VectorOperation::insert);
          B[c].compress(VectorOperation::insert);
          scalar_space.constraints().distribute(A[c]);
          scalar_space.constraints().distribute(B[c]);
          (c < n_tensor_components ? this->maxwell[c] : this->maxwell_hoop) =
            A[c];
          (c < n_tensor_components ? this->total[c] : this->total_hoop) = B[c];
        }
    }



    template <int dim>
    std::pair<double, double>
    TransportedFields<dim>::tensor_eigenvalue_range(
      const ScalarSpace<dim> &scalar_space,
      const bool              axisymmetric) const
    {
      double smallest = std::numeric_limits<double>::max();
      double largest  = std::numeric_limits<double>::lowest();
      for (const types::global_dof_index i : scalar_space.owned())
        if (level_set(i) < 0)
          for (const auto &[tensor, hoop] :
               {std::make_pair(&maxwell, &maxwell_hoop),
                std::make_pair(&total, &total_hoop)})
            {
              SymmetricTensor<2, dim> t;
              for (unsigned int c = 0; c < n_tensor_components; ++c)
                t[SymmetricTensor<2, dim>::unrolled_to_component_indices(c)] =
                  (*tensor)[c](i);
              const auto values = eigenvalues(t);
              smallest          = std::min(smallest, values[dim - 1]);
              largest           = std::max(largest, values[0]);
              // The hoop component is an eigenvalue of its own.
              if (axisymmetric)
                {
                  smallest = std::min(smallest, (*hoop)(i));
                  largest  = std::max(largest, (*hoop)(i));
                }
            }
      const MPI_Comm comm = scalar_space.dof_handler().get_communicator();
      return {Utilities::MPI::min(smallest, comm),
              Utilities::MPI::max(largest, comm)};
    }



    template <int dim>
    void
    TransportedFields<dim>::extend_tensors(const ScalarSpace<dim> &scalar_space,
                                           const bool              axisymmetric,
                                           TimerOutput            &timer)
    {
      TimerOutput::Scope scope(timer, "tensor extension");
      const MPI_Comm     comm = scalar_space.dof_handler().get_communicator();

      // The tensor fields one after the other: in-plane components of A1,
      // of B, then (axisymmetric) the two hoop components.
      std::vector<Vector *> tensor_fields;
      for (unsigned int c = 0; c < n_tensor_components; ++c)
        tensor_fields.push_back(&maxwell[c]);
      for (unsigned int c = 0; c < n_tensor_components; ++c)
        tensor_fields.push_back(&total[c]);
      if (axisymmetric)
        {
          tensor_fields.push_back(&maxwell_hoop);
          tensor_fields.push_back(&total_hoop);
        }
      const unsigned int n_fields = tensor_fields.size();

      // The sample's vertices of the cells the surface cuts, each listed by
      // the rank that owns it (its cut cells may be ghosts there).
      std::map<types::global_dof_index, Point<dim>> sources;
      for (const auto &cell :
           scalar_space.dof_handler().active_cell_iterators())
        if (!cell->is_artificial())
          {
            const auto [lowest, highest] = vertex_range<dim>(cell, level_set);
            if (!(lowest < 0 && highest >= 0))
              continue;
            for (const unsigned int v : cell->vertex_indices())
              {
                const types::global_dof_index dof =
                  cell->vertex_dof_index(v, 0);
                if (scalar_space.owned().is_element(dof) && level_set(dof) < 0)
                  sources.emplace(dof, cell->vertex(v));
              }
          }
      // Every rank needs all of them: position, then the tensors.
      std::vector<double> packed;
      packed.reserve(sources.size() * (dim + n_fields));
      for (const auto &[dof, x] : sources)
        {
          for (unsigned int d = 0; d < dim; ++d)
            packed.push_back(x[d]);
          for (const Vector *field : tensor_fields)
            packed.push_back((*field)(dof));
        }
      std::vector<Point<dim>> points;
      std::vector<double>     values;
      for (const std::vector<double> &part :
           Utilities::MPI::all_gather(comm, packed))
        for (std::size_t k = 0; k < part.size(); k += dim + n_fields)
          {
            Point<dim> x;
            for (unsigned int d = 0; d < dim; ++d)
              x[d] = part[k + d];
            points.push_back(x);
            values.insert(values.end(),
                          part.begin() + k + dim,
                          part.begin() + k + dim + n_fields);
          }
      if (points.empty())
        return;

      const auto          tree = pack_rtree_of_indices(points);
      std::vector<Vector> extended(n_fields);
      for (unsigned int k = 0; k < n_fields; ++k)
        {
          extended[k].reinit(scalar_space.owned(), comm);
          extended[k] = *tensor_fields[k];
        }
      // On a structured mesh a node often has several nearest sources at
      // the same distance: they are averaged, so that the result does not
      // depend on the order of the points (nor on the partition).
      std::vector<std::size_t> nearest;
      for (const auto &[dof, x] : scalar_space.owned_dof_positions())
        if (level_set(dof) >= 0)
          {
            nearest.clear();
            tree.query(boost::geometry::index::nearest(x, 8),
                       std::back_inserter(nearest));
            double closest = std::numeric_limits<double>::max();
            for (const std::size_t j : nearest)
              closest = std::min(closest, x.distance(points[j]));
            std::vector<double> mean(n_fields, 0.);
            unsigned int        n_closest = 0;
            for (const std::size_t j : nearest)
              if (x.distance(points[j]) <= closest * (1 + 1e-10))
                {
                  ++n_closest;
                  for (unsigned int k = 0; k < n_fields; ++k)
                    mean[k] += values[j * n_fields + k];
                }
            for (unsigned int k = 0; k < n_fields; ++k)
              extended[k](dof) = mean[k] / n_closest;
          }
      for (unsigned int k = 0; k < n_fields; ++k)
        {
          extended[k].compress(VectorOperation::insert);
          scalar_space.constraints().distribute(extended[k]);
          *tensor_fields[k] = extended[k];
        }
    }



    template struct TransportedFields<2>;
    template struct TransportedFields<3>;
  } // namespace Fluid
} // namespace Spheroid
