// Transport of the level set and the elastic tensors, the tensors' local
// update, the volume correction and the interface measures of the fluid.
//
// Every scalar field c (phi and each tensor component) obeys
// dc/dt + u . grad c = 0 between the local updates; the theta scheme
// (Crank-Nicolson by default, implicit Euler on request) with SUPG (the
// whole residual tested with N + delta u . grad N,
// delta = (4/dt^2 + 4 |u|^2/h^2)^-1/2) gives one matrix for all of them,
// factorised once per step.

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/hp/q_collection.h>
#include <deal.II/non_matching/fe_immersed_values.h>
#include <deal.II/non_matching/quadrature_generator.h>
#include <deal.II/numerics/vector_tools.h>

#include <spheroid/fluid/field_tools.h>
#include <spheroid/fluid/fluid_model.h>

#include <cmath>
#include <limits>

namespace Spheroid
{
  namespace Fluid
  {
    using namespace dealii;

    namespace
    {
      /// SUPG parameter of a time step for advection with speed |u| on a
      /// cell of size h.
      template <int dim>
      double
      supg_parameter(const double dt, const Tensor<1, dim> &u, const double h)
      {
        return 1 / std::sqrt(4 / (dt * dt) + 4 * u.norm_square() / (h * h));
      }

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
    FluidModel<dim>::assemble_transport(
      const Vector                      &velocity_field,
      const std::vector<const Vector *> &sources,
      std::vector<Vector>               &right_hand_sides)
    {
      TimerOutput::Scope scope(context.timer, "transport assembly");
      const FEValuesExtractors::Vector velocity(0);
      FEValues<dim>                    scalar_values(mapping,
                                  scalar_fe,
                                  quadrature,
                                  update_values | update_gradients |
                                    update_JxW_values);
      FEValues<dim> flow_values(mapping, flow_fe, quadrature, update_values);
      // At open faces where the medium flows in, each field keeps the value
      // it had there (far field), imposed weakly by the upwind flux
      // int |u.n| (c - c_old) N ds.
      const QGauss<dim - 1> face_quadrature(2);
      FEFaceValues<dim>     face_values(mapping,
                                    scalar_fe,
                                    face_quadrature,
                                    update_values | update_normal_vectors |
                                      update_JxW_values);
      FEFaceValues<dim>     flow_face_values(mapping,
                                         flow_fe,
                                         face_quadrature,
                                         update_values);

      const unsigned int                  n_q      = quadrature.size();
      const unsigned int                  n_face_q = face_quadrature.size();
      const unsigned int                  n_dofs = scalar_fe.n_dofs_per_cell();
      const unsigned int                  n_fields = sources.size();
      FullMatrix<double>                  cell_matrix(n_dofs, n_dofs);
      std::vector<dealii::Vector<double>> cell_rhs(
        n_fields, dealii::Vector<double>(n_dofs));
      std::vector<types::global_dof_index>     dof_indices(n_dofs);
      std::vector<Tensor<1, dim>>              u(n_q), u_face(n_face_q);
      std::vector<std::vector<Tensor<1, dim>>> grad_c_old(
        n_fields, std::vector<Tensor<1, dim>>(n_q));
      // theta = 1: implicit Euler; 1/2: Crank-Nicolson (second order, no
      // damping of a surface that turns).
      const double                     theta = parameters.transport_theta;
      std::vector<std::vector<double>> c_old(n_fields,
                                             std::vector<double>(n_q)),
        c_face(n_fields, std::vector<double>(n_face_q));
      std::vector<double> test(n_dofs);

      transport_matrix = 0;
      for (Vector &rhs : right_hand_sides)
        rhs = 0;
      for (const auto &cell : scalar_dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            scalar_values.reinit(cell);
            flow_values.reinit(same_cell<dim>(cell, flow_dof_handler));
            flow_values[velocity].get_function_values(velocity_field, u);
            for (unsigned int k = 0; k < n_fields; ++k)
              {
                scalar_values.get_function_values(*sources[k], c_old[k]);
                if (theta < 1)
                  scalar_values.get_function_gradients(*sources[k],
                                                       grad_c_old[k]);
              }
            const double h = cell->diameter() / std::sqrt(1. * dim);
            cell_matrix    = 0;
            for (auto &r : cell_rhs)
              r = 0;
            for (unsigned int q = 0; q < n_q; ++q)
              {
                const double delta = supg_parameter(step_length, u[q], h);
                const double JxW   = scalar_values.JxW(q);
                for (unsigned int i = 0; i < n_dofs; ++i)
                  test[i] = scalar_values.shape_value(i, q) +
                            delta * (u[q] * scalar_values.shape_grad(i, q));
                for (unsigned int i = 0; i < n_dofs; ++i)
                  {
                    for (unsigned int j = 0; j < n_dofs; ++j)
                      cell_matrix(i, j) +=
                        (scalar_values.shape_value(j, q) / step_length +
                         theta * (u[q] * scalar_values.shape_grad(j, q))) *
                        test[i] * JxW;
                    for (unsigned int k = 0; k < n_fields; ++k)
                      cell_rhs[k](i) +=
                        (c_old[k][q] / step_length -
                         (theta < 1 ? (1 - theta) * (u[q] * grad_c_old[k][q]) :
                                      0.)) *
                        test[i] * JxW;
                  }
              }

            if (cell->at_boundary())
              for (const unsigned int f : cell->face_indices())
                if (cell->face(f)->at_boundary() &&
                    cell->face(f)->boundary_id() ==
                      Geometry::BoundaryId::free_surface)
                  {
                    face_values.reinit(cell, f);
                    flow_face_values.reinit(same_cell<dim>(cell,
                                                           flow_dof_handler),
                                            f);
                    flow_face_values[velocity].get_function_values(
                      velocity_field, u_face);
                    for (unsigned int k = 0; k < n_fields; ++k)
                      face_values.get_function_values(*sources[k], c_face[k]);
                    for (unsigned int q = 0; q < n_face_q; ++q)
                      {
                        const double inflow =
                          -(u_face[q] * face_values.normal_vector(q));
                        if (inflow <= 0)
                          continue;
                        for (unsigned int i = 0; i < n_dofs; ++i)
                          {
                            const double w = inflow *
                                             face_values.shape_value(i, q) *
                                             face_values.JxW(q);
                            for (unsigned int j = 0; j < n_dofs; ++j)
                              cell_matrix(i, j) +=
                                w * face_values.shape_value(j, q);
                            for (unsigned int k = 0; k < n_fields; ++k)
                              cell_rhs[k](i) += w * c_face[k][q];
                          }
                      }
                  }

            cell->get_dof_indices(dof_indices);
            scalar_constraints.distribute_local_to_global(cell_matrix,
                                                          dof_indices,
                                                          transport_matrix);
            for (unsigned int k = 0; k < n_fields; ++k)
              scalar_constraints.distribute_local_to_global(
                cell_rhs[k], dof_indices, right_hand_sides[k]);
          }
      transport_matrix.compress(VectorOperation::add);
      for (Vector &rhs : right_hand_sides)
        rhs.compress(VectorOperation::add);
    }



    template <int dim>
    void
    FluidModel<dim>::transport(const ScalarFields &from,
                               ScalarFields       &to,
                               const Vector       &velocity_field)
    {
      std::vector<const Vector *> sources = {&from.level_set};
      std::vector<Vector *>       targets = {&to.level_set};
      for (unsigned int c = 0; c < n_tensor_components; ++c)
        {
          sources.push_back(&from.maxwell[c]);
          targets.push_back(&to.maxwell[c]);
          sources.push_back(&from.total[c]);
          targets.push_back(&to.total[c]);
        }
      if (context.geometry.is_axisymmetric())
        {
          sources.push_back(&from.maxwell_hoop);
          targets.push_back(&to.maxwell_hoop);
          sources.push_back(&from.total_hoop);
          targets.push_back(&to.total_hoop);
        }
      std::vector<Vector> right_hand_sides(sources.size(),
                                           Vector(scalar_owned,
                                                  context.mpi_communicator));
      // One matrix and all right-hand sides in one pass over the cells; one
      // factorisation for all fields.
      assemble_transport(velocity_field, sources, right_hand_sides);

      TimerOutput::Scope scope(context.timer, "transport solve");
      for (unsigned int k = 0; k < sources.size(); ++k)
        {
          transport_rhs = right_hand_sides[k];
          transport_solver.solve(transport_matrix,
                                 transport_owned_solution,
                                 transport_rhs,
                                 k == 0);
          scalar_constraints.distribute(transport_owned_solution);
          *targets[k] = transport_owned_solution;
        }
    }



    template <int dim>
    void
    FluidModel<dim>::update_tensors(const Vector &velocity_field,
                                    ScalarFields &updated)
    {
      TimerOutput::Scope               scope(context.timer, "tensor update");
      const FEValuesExtractors::Vector velocity(0);
      // Each node's tensors are updated with the sample's velocity gradient
      // lumped to that node (its H-weighted mean over the cells around the
      // node): a node changes by its own step deformation only, so nothing
      // is averaged from step to step.  (Updating at the quadrature points
      // and projecting back to the nodes smoothed the tensors once a step;
      // over the 192 steps of a compression and hold that spread the
      // surface's deficit 40 um into the sample, and the hold force of the
      // homogeneous cylinder on R/16 came out 20 % low instead of 10 %.)
      // Where a node's transported tensors are not positive definite (SUPG
      // overshoots at a surface that leaves a plate) or its gradient would
      // fold the step's deformation, the node takes the lumped projection
      // of the tensors updated at the quadrature points around it: a
      // positive-weighted mean of positive definite tensors.
      const QGauss<dim>                    nodal_quadrature(2);
      FEValues<dim>                        scalar_values(mapping,
                                  scalar_fe,
                                  nodal_quadrature,
                                  update_values | update_JxW_values);
      FEValues<dim>                        flow_values(mapping,
                                flow_fe,
                                nodal_quadrature,
                                update_values | update_gradients |
                                  update_quadrature_points);
      const unsigned int                   n_q    = nodal_quadrature.size();
      const unsigned int                   n_dofs = scalar_fe.n_dofs_per_cell();
      std::vector<types::global_dof_index> dof_indices(n_dofs);
      std::vector<Tensor<2, dim>>          L(n_q);
      std::vector<Tensor<1, dim>>          v(n_q);
      const bool axisymmetric = context.geometry.is_axisymmetric();
      ScalarValuesAtPoints<dim> scalars(n_q, axisymmetric);
      const double              eps = smoothing_width();

      // Sums over the cells around each node, writable on ghost nodes too.
      const MPI_Comm comm     = context.mpi_communicator;
      const auto     node_sum = [&]() {
        Vector sum;
        sum.reinit(scalar_owned, scalar_relevant, comm, true);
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

      for (const auto &cell : scalar_dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            scalar_values.reinit(cell);
            flow_values.reinit(same_cell<dim>(cell, flow_dof_handler));
            flow_values[velocity].get_function_gradients(velocity_field, L);
            flow_values[velocity].get_function_values(velocity_field, v);
            scalars.evaluate(scalar_values, transported);
            cell->get_dof_indices(dof_indices);
            for (unsigned int q = 0; q < n_q; ++q)
              {
                // Only sample material updates the tensors: the ambient
                // medium's velocity gradients (large where it is squeezed
                // out of a narrow gap) must not leak into the nodes on the
                // sample's surface.
                const double H = smoothed_heaviside(-scalars.level_set[q], eps);
                for (unsigned int i = 0; i < n_dofs; ++i)
                  support(dof_indices[i]) +=
                    scalar_values.shape_value(i, q) * scalar_values.JxW(q);
                const double hoop_rate =
                  axisymmetric ? v[q][0] / flow_values.quadrature_point(q)[0] :
                                 0.;
                const Tensor<2, 3> L_3d = embedded<dim>(L[q], hoop_rate);
                if (H == 0 || !law.admissible(L_3d))
                  continue;
                const ElasticTensors<3> tensors =
                  law.updated_tensors(scalars.tensors(q), L_3d);
                for (unsigned int i = 0; i < n_dofs; ++i)
                  {
                    const double w = H * scalar_values.shape_value(i, q) *
                                     scalar_values.JxW(q);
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
          A[c].reinit(scalar_owned, comm);
          B[c].reinit(scalar_owned, comm);
        }
      for (const types::global_dof_index i : scalar_owned)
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
          scalar_constraints.distribute(A[c]);
          scalar_constraints.distribute(B[c]);
          (c < n_tensor_components ? updated.maxwell[c] :
                                     updated.maxwell_hoop) = A[c];
          (c < n_tensor_components ? updated.total[c] : updated.total_hoop) =
            B[c];
        }
    }



    template <int dim>
    std::pair<double, double>
    FluidModel<dim>::sample_volume_and_area(const Vector &level_set) const
    {
      // Cells inside count whole; in the cells the surface cuts, quadrature
      // on the region phi < 0 and on phi = 0 (deal.II's NonMatching
      // generator), so that the volume is a smooth function of phi.
      const hp::QCollection<1>                      rule(QGauss<1>(3));
      NonMatching::DiscreteQuadratureGenerator<dim> generator(
        rule, scalar_dof_handler, level_set);
      const Geometry::SampleGeometry<dim> &geometry = context.geometry;
      // Whole cells inside: their measure, or (axisymmetric) the integral of
      // 2 pi r over them.
      FEValues<dim> whole_cell(mapping,
                               scalar_fe,
                               QGauss<dim>(2),
                               update_quadrature_points | update_JxW_values);
      double        volume = 0, area = 0;
      for (const auto &cell : scalar_dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const auto [lowest, highest] = vertex_range<dim>(cell, level_set);
            if (!(lowest < 0))
              continue;
            if (!(highest >= 0))
              {
                if (!geometry.is_axisymmetric())
                  volume += cell->measure();
                else
                  {
                    whole_cell.reinit(cell);
                    for (const unsigned int q :
                         whole_cell.quadrature_point_indices())
                      volume +=
                        whole_cell.JxW(q) *
                        geometry.measure_weight(whole_cell.quadrature_point(q));
                  }
                continue;
              }
            generator.generate(cell);
            const Quadrature<dim> &inside = generator.get_inside_quadrature();
            if (inside.size() > 0)
              {
                FEValues<dim> values(mapping,
                                     scalar_fe,
                                     inside,
                                     update_quadrature_points |
                                       update_JxW_values);
                values.reinit(cell);
                for (const unsigned int q : values.quadrature_point_indices())
                  volume += values.JxW(q) *
                            geometry.measure_weight(values.quadrature_point(q));
              }
            const NonMatching::ImmersedSurfaceQuadrature<dim> &surface =
              generator.get_surface_quadrature();
            if (surface.size() > 0)
              {
                NonMatching::FEImmersedSurfaceValues<dim> values(
                  mapping,
                  scalar_fe,
                  surface,
                  update_quadrature_points | update_JxW_values);
                values.reinit(cell);
                for (const unsigned int q : values.quadrature_point_indices())
                  area += values.JxW(q) *
                          geometry.measure_weight(values.quadrature_point(q));
              }
          }
      const MPI_Comm comm = context.mpi_communicator;
      return {Utilities::MPI::sum(volume, comm),
              Utilities::MPI::sum(area, comm)};
    }



    template <int dim>
    void
    FluidModel<dim>::restore_volume(Vector &level_set)
    {
      TimerOutput::Scope scope(context.timer, "volume correction");
      // Newton on a constant shift s of phi: dV/ds = -(surface area).  (A
      // shift that spares the surface under the plates was tried and made
      // the hold force worse; see doc/fluid-model.md.)
      // The shifted surface must stay out of the plates too; the surface
      // held at a plate does not move with s, so Newton with the whole area
      // as derivative converges linearly there: a few more iterations.
      Vector owned(scalar_owned, context.mpi_communicator);
      owned = level_set;
      for (unsigned int iteration = 0; iteration < 8; ++iteration)
        {
          const auto [volume, area] = sample_volume_and_area(level_set);
          const double excess       = volume - initial_volume;
          if (std::abs(excess) < 1e-10 * initial_volume || !(area > 0))
            break;
          owned.add(excess / area);
          level_set = owned;
          keep_out_of_plates(level_set);
          owned = level_set;
        }
    }



    template <int dim>
    void
    FluidModel<dim>::keep_out_of_plates(Vector &level_set) const
    {
      // A plate is a rigid obstacle: no sample at the vertices beyond its
      // face (d_p = side (z - z_plate) > 0), where phi becomes at least
      // d_p.  Without this the transported surface can slip through a plate
      // by more than a cell, spread there along it, and the penalty turns
      // the slip into force spikes (the paper scene's hold had them).
      // Vertices before the face are left alone: raising phi there as well
      // (the intersection max(phi, d_p) everywhere) shaves the sample's
      // contact face by a fraction of a cell each step, which the volume
      // correction puts back at the free surface as material at rest, and
      // the force fell 8 % short in 12 s of compression.  The 1e-3 cells
      // keep phi off zero at vertices on the plate's face (the cut-cell
      // quadrature needs a sign).
      if (plates.plates.empty())
        return;
      const double offset = 1e-3 * minimal_cell_size;
      Vector       owned(scalar_owned, context.mpi_communicator);
      owned = level_set;
      for (const auto &[dof, x] : scalar_dof_positions)
        {
          const double z   = x[dim - 1];
          double       phi = owned(dof);
          for (const Contact::RigidPlate &plate : plates.plates)
            {
              const double beyond = plate.side * (z - plate.position);
              if (beyond > 0)
                phi = std::max(phi, beyond + offset);
            }
          owned(dof) = phi;
        }
      owned.compress(VectorOperation::insert);
      scalar_constraints.distribute(owned);
      level_set = owned;
    }



    template <int dim>
    std::pair<double, double>
    FluidModel<dim>::interface_extent(const Vector      &level_set,
                                      const unsigned int direction) const
    {
      // Lowest and highest point of the sample: the vertical coordinates of
      // inside vertices and of the zero crossings along cell edges (phi is
      // linear along an edge of a Q1 cell).
      double lowest  = std::numeric_limits<double>::max();
      double highest = std::numeric_limits<double>::lowest();
      for (const auto &cell : scalar_dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          for (unsigned int l = 0; l < GeometryInfo<dim>::lines_per_cell; ++l)
            {
              const unsigned int a =
                GeometryInfo<dim>::line_to_cell_vertices(l, 0);
              const unsigned int b =
                GeometryInfo<dim>::line_to_cell_vertices(l, 1);
              const double phi_a = level_set(cell->vertex_dof_index(a, 0));
              const double phi_b = level_set(cell->vertex_dof_index(b, 0));
              const double z_a   = cell->vertex(a)[direction];
              const double z_b   = cell->vertex(b)[direction];
              for (const auto &[phi_v, z_v] :
                   {std::make_pair(phi_a, z_a), std::make_pair(phi_b, z_b)})
                if (phi_v <= 0)
                  {
                    lowest  = std::min(lowest, z_v);
                    highest = std::max(highest, z_v);
                  }
              if (phi_a * phi_b < 0)
                {
                  const double z = z_a + (z_b - z_a) * phi_a / (phi_a - phi_b);
                  lowest         = std::min(lowest, z);
                  highest        = std::max(highest, z);
                }
            }
      const MPI_Comm comm = context.mpi_communicator;
      return {Utilities::MPI::min(lowest, comm),
              Utilities::MPI::max(highest, comm)};
    }



    template <int dim>
    double
    FluidModel<dim>::interface_courant_number(
      const Vector &velocity_field) const
    {
      // The velocity at the vertices of the cells the zero level set cuts.
      const FEValuesExtractors::Vector velocity(0);
      const QTrapezoid<dim>            vertices;
      FEValues<dim> values(mapping, flow_fe, vertices, update_values);
      std::vector<Tensor<1, dim>> u(vertices.size());
      double                      courant = 0;
      for (const auto &cell : scalar_dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() && is_cut(cell))
          {
            values.reinit(same_cell<dim>(cell, flow_dof_handler));
            values[velocity].get_function_values(velocity_field, u);
            const double h = cell->minimum_vertex_distance();
            for (const Tensor<1, dim> &u_q : u)
              courant = std::max(courant, u_q.norm() * step_length / h);
          }
      return Utilities::MPI::max(courant, context.mpi_communicator);
    }



    template <int dim>
    std::pair<double, double>
    FluidModel<dim>::tensor_eigenvalue_range(const ScalarFields &f) const
    {
      double smallest = std::numeric_limits<double>::max();
      double largest  = std::numeric_limits<double>::lowest();
      for (const types::global_dof_index i : scalar_owned)
        if (f.level_set(i) < 0)
          for (const auto &[tensor, hoop] :
               {std::make_pair(&f.maxwell, &f.maxwell_hoop),
                std::make_pair(&f.total, &f.total_hoop)})
            {
              SymmetricTensor<2, dim> t;
              for (unsigned int c = 0; c < n_tensor_components; ++c)
                t[SymmetricTensor<2, dim>::unrolled_to_component_indices(c)] =
                  (*tensor)[c](i);
              const auto values = eigenvalues(t);
              smallest          = std::min(smallest, values[dim - 1]);
              largest           = std::max(largest, values[0]);
              // The hoop component is an eigenvalue of its own.
              if (context.geometry.is_axisymmetric())
                {
                  smallest = std::min(smallest, (*hoop)(i));
                  largest  = std::max(largest, (*hoop)(i));
                }
            }
      const MPI_Comm comm = context.mpi_communicator;
      return {Utilities::MPI::min(smallest, comm),
              Utilities::MPI::max(largest, comm)};
    }



    template <int dim>
    std::vector<Point<dim>>
    FluidModel<dim>::surface_points(const Vector &level_set,
                                    Vector       *on_surface) const
    {
      // deal.II's cut-cell surface quadrature: three points per cut cell
      // and direction on the zero level set of the Q1 phi.
      const hp::QCollection<1>                      rule(QGauss<1>(3));
      NonMatching::DiscreteQuadratureGenerator<dim> generator(
        rule, scalar_dof_handler, level_set);
      std::vector<Point<dim>>              points;
      std::vector<types::global_dof_index> dof_indices(
        scalar_fe.n_dofs_per_cell());
      for (const auto &cell : scalar_dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const auto [lowest, highest] = vertex_range<dim>(cell, level_set);
            if (!(lowest < 0 && highest > 0))
              continue;
            generator.generate(cell);
            const NonMatching::ImmersedSurfaceQuadrature<dim> &surface =
              generator.get_surface_quadrature();
            if (surface.size() == 0)
              continue;
            NonMatching::FEImmersedSurfaceValues<dim> values(
              mapping,
              scalar_fe,
              surface,
              update_quadrature_points | update_JxW_values);
            values.reinit(cell);
            for (const unsigned int q : values.quadrature_point_indices())
              points.push_back(values.quadrature_point(q));
            if (on_surface != nullptr)
              {
                cell->get_dof_indices(dof_indices);
                // Added, not set: every rank then compresses in the same
                // mode, also one that owns no cut cell (with a set, the
                // ranks with cut cells and those without took different
                // collective paths in compress and waited for each other
                // forever; seen on the 3D octant on 2 ranks).
                for (const types::global_dof_index i : dof_indices)
                  (*on_surface)(i) += 1;
              }
          }
      return points;
    }



    template <int dim>
    void
    FluidModel<dim>::reinitialise(Vector &level_set) const
    {
      // The transport and the volume correction let |grad phi| drift from 1
      // (0.8 to 0.9 after the cylinder's compression), and the widths of
      // the smoothed sample indicator and of the plates' clearance are
      // measured in phi.  The vertices of the cells the surface cuts keep
      // their phi, so neither the surface nor the volume moves; every other
      // vertex gets sign(phi) times its distance to the nearest point of the
      // surface's quadrature.  Such a vertex is at least a cell from the
      // surface, where sampling the surface at a spacing s overestimates
      // the distance by at most s^2 / (8 h): about 1/70 of a cell here.
      // (A search over all points; a tree would do on larger meshes.)
      TimerOutput::Scope scope(context.timer, "reinitialisation");
      const MPI_Comm     comm = context.mpi_communicator;
      Vector             on_surface;
      on_surface.reinit(scalar_owned, scalar_relevant, comm, true);
      std::vector<Point<dim>> points;
      for (const auto &part :
           Utilities::MPI::all_gather(comm,
                                      surface_points(level_set, &on_surface)))
        points.insert(points.end(), part.begin(), part.end());
      on_surface.compress(VectorOperation::add);
      if (points.empty())
        return;

      Vector owned(scalar_owned, comm);
      owned = level_set;
      for (const auto &[dof, x] : scalar_dof_positions)
        {
          if (on_surface(dof) > 0)
            continue;
          double nearest = std::numeric_limits<double>::max();
          for (const Point<dim> &p : points)
            nearest = std::min(nearest, x.distance_square(p));
          owned(dof) = (owned(dof) < 0 ? -1. : 1.) * std::sqrt(nearest);
        }
      owned.compress(VectorOperation::insert);
      scalar_constraints.distribute(owned);
      level_set = owned;
    }



    namespace
    {
      /// A velocity field as the flow system's function (pressure 0).
      template <int dim>
      class FlowFromVelocity : public Function<dim>
      {
      public:
        explicit FlowFromVelocity(const Function<dim> &velocity)
          : Function<dim>(dim + 1)
          , velocity(velocity)
        {}

        double
        value(const Point<dim> &x, const unsigned int component) const override
        {
          return component < dim ? velocity.value(x, component) : 0.;
        }

      private:
        const Function<dim> &velocity;
      };
    } // namespace



    template <int dim>
    void
    FluidModel<dim>::move_sample(const Function<dim> &velocity, const double dt)
    {
      AssertDimension(velocity.n_components, dim);
      step_length = dt;
      plates      = context.geometry.plates(0, false);
      VectorTools::interpolate(mapping,
                               flow_dof_handler,
                               FlowFromVelocity<dim>(velocity),
                               flow_owned_solution);
      flow_solution = flow_owned_solution;
      transport(fields, transported, flow_solution);
      new_fields = transported;
      restore_volume(new_fields.level_set);
      if (parameters.reinitialise_level_set)
        reinitialise(new_fields.level_set);
      accept_time_step();
    }



    template <int dim>
    double
    FluidModel<dim>::sample_volume() const
    {
      return context.geometry.volume_factor() *
             sample_volume_and_area(fields.level_set).first;
    }



    template <int dim>
    double
    FluidModel<dim>::surface_error(const Function<dim> &exact) const
    {
      double error = 0;
      for (const Point<dim> &x : surface_points(fields.level_set, nullptr))
        error = std::max(error, std::abs(exact.value(x)));
      return Utilities::MPI::max(error, context.mpi_communicator);
    }



    template <int dim>
    double
    FluidModel<dim>::level_set_error(const Function<dim> &exact,
                                     const double         band) const
    {
      double error = 0;
      for (const auto &[dof, x] : scalar_dof_positions)
        {
          const double d = exact.value(x);
          if (std::abs(d) < band)
            error = std::max(error, std::abs(fields.level_set(dof) - d));
        }
      return Utilities::MPI::max(error, context.mpi_communicator);
    }



    template class FluidModel<2>;
    template class FluidModel<3>;
  } // namespace Fluid
} // namespace Spheroid
