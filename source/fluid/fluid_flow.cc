// The fluid's Stokes problem of one step, with the plates, and the von Mises
// stress of the result.
//
// Momentum with test function w (D(w) its symmetric gradient):
//   int 2 eta D(v) : D(w) + H (L Q + Q L^T) : D(w) - p div w
//     + int kappa chi H_a ((v - v_p).n) (w.n)
//     + int_Gamma kappa_s [g]_+ (w.n)
//   = - int H tau_start : D(w),
// continuity -int q div v = 0.  H is the smoothed sample indicator,
// eta = H eta_s + (1 - H) eta_ambient, L = grad v, (tau_start, Q) the stress
// predictor of FluidLaw.  The second line keeps the ambient medium from
// flowing through a plate: chi is the smoothed indicator of the plate's
// region, H_a that of the ambient medium clear of the sample (1 where
// phi > 3 eps, 0 where phi < eps), n the plate normal pointing into the
// plate, v_p its velocity (with sticking all components of v - v_p).  The
// third is the solid's unilateral penalty on the sample's surface Gamma (the
// zero level set): g = d + dt v.n, d the depth of the surface point beyond
// the plate's face at t_n+1; the plates push, never pull.  The force on the
// upper plate is the reaction of both plate terms.
//
// The law works on 3D tensors.  In an axisymmetric scene (x_0 = r) the third
// direction is the hoop one: a velocity N e_r has the hoop rate N/r, which
// enters D(w), div w and L, and every integral carries 2 pi r.  See
// doc/fluid-model.md.

#include <deal.II/fe/fe_values.h>
#include <deal.II/hp/q_collection.h>
#include <deal.II/non_matching/fe_immersed_values.h>
#include <deal.II/non_matching/quadrature_generator.h>

#include <spheroid/core/von_mises.h>
#include <spheroid/fluid/field_tools.h>
#include <spheroid/fluid/fluid_model.h>

#include <array>
#include <cmath>

namespace Spheroid
{
  namespace Fluid
  {
    using namespace dealii;

    template <int dim>
    double
    FluidModel<dim>::smoothing_width() const
    {
      return parameters.interface_thickness * minimal_cell_size;
    }



    template <int dim>
    void
    FluidModel<dim>::assemble_flow()
    {
      TimerOutput::Scope               scope(context.timer, "flow assembly");
      const FEValuesExtractors::Vector velocity(0);
      const FEValuesExtractors::Scalar pressure(dim);
      FEValues<dim>                    flow_values(mapping,
                                flow_fe,
                                quadrature,
                                update_values | update_gradients |
                                  update_quadrature_points | update_JxW_values);
      FEValues<dim>                    scalar_values(mapping,
                                  scalar_space.fe(),
                                  quadrature,
                                  update_values);
      const unsigned int               n_q    = quadrature.size();
      const unsigned int               n_dofs = flow_fe.n_dofs_per_cell();

      FullMatrix<double>                   cell_matrix(n_dofs, n_dofs);
      dealii::Vector<double>               cell_rhs(n_dofs);
      std::vector<types::global_dof_index> dof_indices(n_dofs);
      const bool axisymmetric = context.geometry.is_axisymmetric();
      ScalarValuesAtPoints<dim>   scalars(n_q, axisymmetric);
      const std::vector<double>  &level_set = scalars.level_set;
      std::vector<Tensor<1, dim>> v_old(n_q);
      // The velocity shape functions of node I are N_I e_a, with local
      // indices node_dofs[I][a]: the kernel works on node pairs.
      const unsigned int n_nodes = flow_fe.base_element(0).n_dofs_per_cell();
      std::vector<std::array<unsigned int, dim>> node_dofs(n_nodes);
      std::vector<unsigned int>                  pressure_dofs;
      for (unsigned int i = 0; i < n_dofs; ++i)
        {
          const auto [component, index] = flow_fe.system_to_component_index(i);
          if (component < dim)
            node_dofs[index][component] = i;
          else
            pressure_dofs.push_back(i);
        }
      std::vector<double>         N(n_nodes), psi(pressure_dofs.size());
      std::vector<double>         hoop(n_nodes); // N_I / r, axisymmetric
      std::vector<Tensor<1, dim>> g(n_nodes), Qg(n_nodes), tau_g(n_nodes);

      const double       eps       = smoothing_width();
      const FluidModuli &moduli    = law.moduli();
      const double weight_density  = context.physics.buoyant_weight_density();
      const double surface_tension = context.physics.surface_tension;
      const bool   inertia         = context.physics.inertia;
      const double rho_s           = context.physics.sample_density;
      const double rho_a           = context.physics.ambient_density;

      flow_bulk_matrix = 0;
      flow_bulk_rhs    = 0;
      // Quadrature on the zero level set of the transported phi in the
      // cells it cuts (for the surface tension).
      // (The generator keeps references: the collection must outlive it.)
      const hp::QCollection<1>                      surface_rule(QGauss<1>(3));
      NonMatching::DiscreteQuadratureGenerator<dim> surface_generator(
        surface_rule, scalar_space.dof_handler(), transported.level_set);

      for (const auto &cell : flow_dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            flow_values.reinit(cell);
            const auto scalar_cell =
              same_cell<dim>(cell, scalar_space.dof_handler());
            scalar_values.reinit(scalar_cell);
            scalars.evaluate(scalar_values, transported);
            if (inertia)
              flow_values[velocity].get_function_values(old_flow_solution,
                                                        v_old);

            cell_matrix = 0;
            cell_rhs    = 0;
            for (unsigned int q = 0; q < n_q; ++q)
              {
                const Point<dim> &x = flow_values.quadrature_point(q);
                const double      JxW =
                  flow_values.JxW(q) * context.geometry.measure_weight(x);
                const double H   = smoothed_heaviside(-level_set[q], eps);
                const double eta = H * moduli.solvent_viscosity +
                                   (1 - H) * parameters.ambient_viscosity;
                const StressPredictor<3> predictor =
                  law.stress_predictor(scalars.tensors(q));
                const Tensor<2, dim> Q =
                  leading_block<dim>(predictor.elastic_viscosity);
                const SymmetricTensor<2, dim> tau_start =
                  leading_block<dim>(predictor.stress_at_start);
                // Hoop parts (axisymmetric): Q_thth, tau_thth.
                const double Q_hoop   = predictor.elastic_viscosity[2][2];
                const double tau_hoop = predictor.stress_at_start[2][2];

                for (unsigned int I = 0; I < n_nodes; ++I)
                  {
                    N[I]     = flow_values.shape_value(node_dofs[I][0], q);
                    g[I]     = flow_values.shape_grad(node_dofs[I][0], q);
                    Qg[I]    = Q * g[I];
                    tau_g[I] = tau_start * g[I];
                    hoop[I]  = axisymmetric ? N[I] / x[0] : 0.;
                  }
                for (unsigned int P_ = 0; P_ < pressure_dofs.size(); ++P_)
                  psi[P_] = flow_values.shape_value(pressure_dofs[P_], q);

                // The plates' forcing of the ambient medium, P (v - v_p):
                // the matrix P and the velocity it pulls towards.
                Tensor<2, dim>                    P;
                Tensor<1, dim>                    P_vp;
                const std::vector<Tensor<2, dim>> forcing =
                  ambient_plate_forcing(x, level_set[q], eps);
                for (unsigned int k = 0; k < forcing.size(); ++k)
                  {
                    Tensor<1, dim> v_plate;
                    v_plate[dim - 1] = plates.plates[k].side * plate_velocity;
                    P += forcing[k];
                    P_vp += forcing[k] * v_plate;
                  }

                // Node pair (I, J), components (a, b), with g = grad N:
                //   2 eta D(N_J e_b) : D(N_I e_a)
                //     = eta (delta_ab gI.gJ + gI_b gJ_a),
                //   H (L Q + Q L^T) : D(w)
                //     = H (delta_ab (Q gJ).gI + gI_b (Q gJ)_a),
                //   P N_J e_b . N_I e_a = P_ab N_I N_J,
                // and the pressure couplings -psi gI_a; axisymmetric, with
                // hoop rates hI = N_I / r of the r components (a = b = 0),
                //   2 eta hI hJ + 2 H Q_thth hI hJ, coupling -psi hI,
                // and the right-hand side -H tau_thth hI.
                const double hoop_hoop = 2 * (eta + H * Q_hoop) * JxW;
                // Inertia, rho ((u - u_n) / dt + u_n . grad u): per node pair
                // rho N_I (N_J / dt + u_n . g_J) on each component, and
                // rho u_n / dt N_I on the right.
                const double rho = H * rho_s + (1 - H) * rho_a;
                for (unsigned int I = 0; I < n_nodes; ++I)
                  {
                    for (unsigned int a = 0; a < dim; ++a)
                      cell_rhs(node_dofs[I][a]) +=
                        (-H * tau_g[I][a] + P_vp[a] * N[I]) * JxW;
                    if (inertia)
                      for (unsigned int a = 0; a < dim; ++a)
                        cell_rhs(node_dofs[I][a]) +=
                          rho * v_old[q][a] / step_length * N[I] * JxW;
                    // Gravity on the sample, less the buoyancy (the ambient
                    // medium's hydrostatic pressure is left out of p).
                    if (weight_density != 0)
                      cell_rhs(node_dofs[I][dim - 1]) -=
                        H * weight_density * N[I] * JxW;
                    if (axisymmetric)
                      {
                        cell_rhs(node_dofs[I][0]) -=
                          H * tau_hoop * hoop[I] * JxW;
                        for (unsigned int J = 0; J < n_nodes; ++J)
                          cell_matrix(node_dofs[I][0], node_dofs[J][0]) +=
                            hoop_hoop * hoop[I] * hoop[J];
                        for (unsigned int P_ = 0; P_ < pressure_dofs.size();
                             ++P_)
                          {
                            const double coupling = -psi[P_] * hoop[I] * JxW;
                            cell_matrix(node_dofs[I][0], pressure_dofs[P_]) +=
                              coupling;
                            cell_matrix(pressure_dofs[P_], node_dofs[I][0]) +=
                              coupling;
                          }
                      }
                    for (unsigned int J = 0; J < n_nodes; ++J)
                      {
                        const double viscous =
                          eta * (g[I] * g[J]) +
                          (inertia ? rho * N[I] *
                                       (N[J] / step_length + v_old[q] * g[J]) :
                                     0.);
                        const double elastic = H * (Qg[J] * g[I]);
                        const double mass    = N[I] * N[J];
                        for (unsigned int a = 0; a < dim; ++a)
                          for (unsigned int b = 0; b < dim; ++b)
                            cell_matrix(node_dofs[I][a], node_dofs[J][b]) +=
                              ((a == b ? viscous + elastic : 0.) +
                               eta * g[I][b] * g[J][a] +
                               H * g[I][b] * Qg[J][a] + P[a][b] * mass) *
                              JxW;
                      }
                    for (unsigned int P_ = 0; P_ < pressure_dofs.size(); ++P_)
                      for (unsigned int a = 0; a < dim; ++a)
                        {
                          const double coupling = -psi[P_] * g[I][a] * JxW;
                          cell_matrix(node_dofs[I][a], pressure_dofs[P_]) +=
                            coupling;
                          cell_matrix(pressure_dofs[P_], node_dofs[I][a]) +=
                            coupling;
                        }
                  }
              }
            if (surface_tension != 0 &&
                LevelSet<dim>::cuts(scalar_cell, transported.level_set))
              {
                surface_generator.generate(cell);
                const NonMatching::ImmersedSurfaceQuadrature<dim> &surface =
                  surface_generator.get_surface_quadrature();
                if (surface.size() > 0)
                  add_surface_tension(cell, surface, cell_matrix, cell_rhs);
              }
            cell->get_dof_indices(dof_indices);
            flow_constraints.distribute_local_to_global(cell_matrix,
                                                        cell_rhs,
                                                        dof_indices,
                                                        flow_bulk_matrix,
                                                        flow_bulk_rhs);
          }
      flow_bulk_matrix.compress(VectorOperation::add);
      flow_bulk_rhs.compress(VectorOperation::add);
    }



    template <int dim>
    std::vector<Tensor<2, dim>>
    FluidModel<dim>::ambient_plate_forcing(const Point<dim> &x,
                                           const double      level_set,
                                           const double      eps) const
    {
      // The ambient medium cannot flow through a plate (with sticking it
      // also moves with it tangentially): a penalty forcing
      // P (v - v_p) in the plate region, acting only clear of the
      // sample's smoothed surface so that it neither holds the sample back
      // tangentially nor pulls it when the plate retracts.  The sample
      // itself meets the plates on its surface (add_surface_contact).
      const bool sticking =
        (context.contact.friction == Contact::Friction::sticking);
      const double ambient = 1 - smoothed_heaviside(2 * eps - level_set, eps);
      std::vector<Tensor<2, dim>> forcing(plates.plates.size());
      for (unsigned int k = 0; k < plates.plates.size(); ++k)
        {
          const Contact::RigidPlate &plate = plates.plates[k];
          const double               chi =
            smoothed_heaviside(plate.side * (x[dim - 1] - plate.position), eps);
          if (chi * ambient == 0)
            continue;
          Tensor<1, dim> n;
          n[dim - 1] = plate.side;
          forcing[k] =
            penalty * chi * ambient *
            (sticking ? Tensor<2, dim>(unit_symmetric_tensor<dim>()) :
                        outer_product(n, n));
        }
      return forcing;
    }



    template <int dim>
    void
    FluidModel<dim>::assemble_contact(const bool first_iterate)
    {
      TimerOutput::Scope scope(context.timer, "flow contact assembly");
      flow_matrix.copy_from(flow_bulk_matrix);
      flow_rhs = flow_bulk_rhs;
      // The copy leaves the vector in insert mode, and the first addition
      // would then finish the insertion, a collective step, on the ranks
      // with cut cells alone: finish it here on all.
      flow_rhs.compress(VectorOperation::insert);
      // (The ambient parts follow from the final iterate.)
      measures = FlowMeasures();
      active_set.begin_iterate(first_iterate);
      if (plates.plates.empty())
        return;

      const unsigned int                   n_dofs = flow_fe.n_dofs_per_cell();
      FullMatrix<double>                   cell_matrix(n_dofs, n_dofs);
      dealii::Vector<double>               cell_rhs(n_dofs);
      std::vector<types::global_dof_index> dof_indices(n_dofs);
      // Quadrature on the zero level set of the transported phi in the
      // cells it cuts.
      // (The generator keeps references: the collection must outlive it.)
      const hp::QCollection<1>                      surface_rule(QGauss<1>(3));
      NonMatching::DiscreteQuadratureGenerator<dim> surface_generator(
        surface_rule, scalar_space.dof_handler(), transported.level_set);
      for (const auto &cell : flow_dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() &&
            LevelSet<dim>::cuts(same_cell<dim>(cell,
                                               scalar_space.dof_handler()),
                                transported.level_set))
          {
            surface_generator.generate(cell);
            const NonMatching::ImmersedSurfaceQuadrature<dim> &surface =
              surface_generator.get_surface_quadrature();
            if (surface.size() == 0)
              continue;
            cell_matrix = 0;
            cell_rhs    = 0;
            add_surface_contact(cell, surface, cell_matrix, cell_rhs);
            cell->get_dof_indices(dof_indices);
            flow_constraints.distribute_local_to_global(
              cell_matrix, cell_rhs, dof_indices, flow_matrix, flow_rhs);
          }
      flow_matrix.compress(VectorOperation::add);
      flow_rhs.compress(VectorOperation::add);

      const MPI_Comm comm = context.mpi_communicator;
      measures.surface    = measures.surface.summed(comm);
      measures.active_points =
        Utilities::MPI::sum(measures.active_points, comm);
      measures.switched_points =
        Utilities::MPI::sum(active_set.n_switched(), comm);
    }



    template <int dim>
    void
    FluidModel<dim>::measure_ambient_forces(const Vector &flow)
    {
      measures.ambient = Contact::PlateForces();
      if (plates.plates.empty())
        return;
      const FEValuesExtractors::Vector velocity(0);
      FEValues<dim>                    flow_values(mapping,
                                flow_fe,
                                quadrature,
                                update_values | update_quadrature_points |
                                  update_JxW_values);
      FEValues<dim>                    scalar_values(mapping,
                                  scalar_space.fe(),
                                  quadrature,
                                  update_values);
      const unsigned int               n_q = quadrature.size();
      std::vector<double>              level_set(n_q);
      std::vector<Tensor<1, dim>>      v(n_q);
      const double                     eps = smoothing_width();
      for (const auto &cell : flow_dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            flow_values.reinit(cell);
            scalar_values.reinit(
              same_cell<dim>(cell, scalar_space.dof_handler()));
            scalar_values.get_function_values(transported.level_set, level_set);
            flow_values[velocity].get_function_values(flow, v);
            for (unsigned int q = 0; q < n_q; ++q)
              {
                const Point<dim> &x = flow_values.quadrature_point(q);
                const std::vector<Tensor<2, dim>> forcing =
                  ambient_plate_forcing(x, level_set[q], eps);
                const double JxW =
                  flow_values.JxW(q) * context.geometry.measure_weight(x);
                for (unsigned int k = 0; k < forcing.size(); ++k)
                  {
                    const Contact::RigidPlate &plate = plates.plates[k];
                    Tensor<1, dim>             n, v_plate;
                    n[dim - 1]       = plate.side;
                    v_plate[dim - 1] = plate.side * plate_velocity;
                    measures.ambient.add(
                      plate, plates, (forcing[k] * (v[q] - v_plate)) * n * JxW);
                  }
              }
          }
      const MPI_Comm comm = context.mpi_communicator;
      measures.ambient    = measures.ambient.summed(comm);
    }



    template <int dim>
    void
    FluidModel<dim>::add_surface_tension(
      const typename DoFHandler<dim>::active_cell_iterator &cell,
      const NonMatching::ImmersedSurfaceQuadrature<dim>    &surface_quadrature,
      FullMatrix<double>                                   &cell_matrix,
      dealii::Vector<double>                               &cell_rhs) const
    {
      // The surface energy gamma |Gamma| does the virtual work
      // -gamma int_Gamma P : grad w ds on a velocity w (P = I - n n, the
      // projection onto the surface; axisymmetric, plus the hoop part
      // w_r / r): the Laplace-Beltrami form of gamma kappa n, with no
      // curvature to compute.  Taken at the surface's position at the end
      // of the step, x + dt u (semi-implicit), it adds
      // dt gamma int grad_Gamma u : grad_Gamma w ds to the matrix, which
      // lifts the explicit capillary step limit (dt below about
      // eta h / gamma).
      TimerOutput::Scope               scope(context.timer, "surface tension");
      const FEValuesExtractors::Vector velocity(0);
      NonMatching::FEImmersedSurfaceValues<dim> values(
        mapping,
        flow_fe,
        surface_quadrature,
        update_values | update_gradients | update_quadrature_points |
          update_normal_vectors | update_JxW_values);
      values.reinit(typename DoFHandler<dim>::cell_iterator(cell));
      const double       gamma        = context.physics.surface_tension;
      const bool         axisymmetric = context.geometry.is_axisymmetric();
      const unsigned int n_dofs       = flow_fe.n_dofs_per_cell();
      std::vector<Tensor<2, dim>> surface_gradient(n_dofs);
      std::vector<double>         hoop(n_dofs);
      for (const unsigned int q : values.quadrature_point_indices())
        {
          const Point<dim>     &x = values.quadrature_point(q);
          const Tensor<1, dim> &n = values.normal_vector(q);
          const double JxW = values.JxW(q) * context.geometry.measure_weight(x);
          const Tensor<2, dim> P =
            Tensor<2, dim>(unit_symmetric_tensor<dim>()) - outer_product(n, n);
          for (unsigned int i = 0; i < n_dofs; ++i)
            {
              surface_gradient[i] = values[velocity].gradient(i, q) * P;
              hoop[i] =
                axisymmetric ? values[velocity].value(i, q)[0] / x[0] : 0.;
            }
          for (unsigned int i = 0; i < n_dofs; ++i)
            {
              // P : grad w = trace of the surface gradient (P P = P).
              cell_rhs(i) -=
                gamma * (trace(surface_gradient[i]) + hoop[i]) * JxW;
              for (unsigned int j = 0; j < n_dofs; ++j)
                cell_matrix(i, j) +=
                  step_length * gamma *
                  (scalar_product(surface_gradient[j], surface_gradient[i]) +
                   hoop[j] * hoop[i]) *
                  JxW;
            }
        }
    }



    template <int dim>
    void
    FluidModel<dim>::add_surface_contact(
      const typename DoFHandler<dim>::active_cell_iterator &cell,
      const NonMatching::ImmersedSurfaceQuadrature<dim>    &surface_quadrature,
      FullMatrix<double>                                   &cell_matrix,
      dealii::Vector<double>                               &cell_rhs)
    {
      // The plates' penalty law (Contact::held_contact_response, the
      // solid's) on the sample's surface: a surface point that will be
      // through a plate at the end of the step is pushed back in proportion
      // to its penetration; the active-set iteration frees the points the
      // plates would pull.  On a surface, unlike a volume, this constrains no
      // layer of the sample and does not lock.
      const FEValuesExtractors::Vector          velocity(0);
      NonMatching::FEImmersedSurfaceValues<dim> surface_values(
        mapping,
        flow_fe,
        surface_quadrature,
        update_values | update_quadrature_points | update_JxW_values);
      // The DoFHandler form of reinit, for the function values below.
      surface_values.reinit(typename DoFHandler<dim>::cell_iterator(cell));
      std::vector<Tensor<1, dim>> v_now(surface_quadrature.size());
      surface_values[velocity].get_function_values(flow_solution, v_now);
      const unsigned int n_dofs = flow_fe.n_dofs_per_cell();

      for (const unsigned int q : surface_values.quadrature_point_indices())
        {
          const Point<dim> &x = surface_values.quadrature_point(q);
          const double      JxW =
            surface_values.JxW(q) * context.geometry.measure_weight(x);
          for (const Contact::RigidPlate &plate : plates.plates)
            {
              // x is where the surface is at t_n, the plate is where it
              // will be at t_n+1, and the surface gets there with v: the
              // law is evaluated at y = x + dt v, anchored (sticking) at x.
              const Point<dim> y   = x + step_length * v_now[q];
              const double     gap = plate.penetration(y);
              const bool       active =
                active_set.hold(x,
                                plate.side == plates.upper.side ? 0 : 1,
                                gap > 0,
                                minimal_cell_size);
              if (!active)
                {
                  ++measures.free_points;
                  continue;
                }
              ++measures.active_points;
              const Contact::ContactResponse<dim> response =
                Contact::held_contact_response(
                  plate, y, x, surface_penalty, context.contact.friction);
              measures.surface.add(plate,
                                   plates,
                                   Contact::plate_load(plate, response) * JxW);
              // The traction is linear in v through y: t(v) = t(y) +
              // S dt (v - v_now) with S its stiffness.
              const Tensor<2, dim> K    = -step_length * response.stiffness;
              const Tensor<1, dim> pull = response.traction + K * v_now[q];
              for (unsigned int i = 0; i < n_dofs; ++i)
                {
                  const Tensor<1, dim> phi_i =
                    surface_values[velocity].value(i, q);
                  cell_rhs(i) += pull * phi_i * JxW;
                  for (unsigned int j = 0; j < n_dofs; ++j)
                    cell_matrix(i, j) +=
                      (K * surface_values[velocity].value(j, q)) * phi_i * JxW;
                }
            }
        }
    }



    template <int dim>
    std::vector<double>
    FluidModel<dim>::cell_von_mises_stress() const
    {
      const FEValuesExtractors::Vector velocity(0);
      const FEValuesExtractors::Scalar pressure(dim);
      FEValues<dim>                    flow_values(mapping,
                                flow_fe,
                                quadrature,
                                update_values | update_gradients |
                                  update_quadrature_points | update_JxW_values);
      FEValues<dim>                    scalar_values(mapping,
                                  scalar_space.fe(),
                                  quadrature,
                                  update_values);
      const unsigned int               n_q = quadrature.size();
      std::vector<double>              pressures(n_q);
      std::vector<Tensor<2, dim>>      gradients(n_q);
      std::vector<Tensor<1, dim>>      velocities(n_q);
      const bool axisymmetric = context.geometry.is_axisymmetric();
      ScalarValuesAtPoints<dim> scalars(n_q, axisymmetric);
      const double              eps = smoothing_width();
      std::vector<double> von_mises(context.triangulation.n_active_cells(), 0);

      for (const auto &cell : flow_dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            flow_values.reinit(cell);
            const auto scalar_cell =
              same_cell<dim>(cell, scalar_space.dof_handler());
            scalar_values.reinit(scalar_cell);
            scalars.evaluate(scalar_values, fields);
            flow_values[velocity].get_function_gradients(flow_solution,
                                                         gradients);
            flow_values[velocity].get_function_values(flow_solution,
                                                      velocities);
            flow_values[pressure].get_function_values(flow_solution, pressures);
            double integral = 0, measure = 0;
            for (unsigned int q = 0; q < n_q; ++q)
              {
                const double H = smoothed_heaviside(-scalars.level_set[q], eps);
                const double hoop_rate =
                  axisymmetric ?
                    velocities[q][0] / flow_values.quadrature_point(q)[0] :
                    0.;
                const SymmetricTensor<2, 3> D =
                  symmetrize(embedded<dim>(gradients[q], hoop_rate));
                // Cauchy stress -p I + tau in 3D (planar flow: tau_33 = 0).
                const SymmetricTensor<2, 3> tau =
                  H * law.extra_stress(D, scalars.tensors(q)) +
                  (1 - H) * 2 * parameters.ambient_viscosity * D;
                integral += von_mises_stress(
                              tau - pressures[q] * unit_symmetric_tensor<3>()) *
                            flow_values.JxW(q);
                measure += flow_values.JxW(q);
              }
            von_mises[cell->active_cell_index()] = integral / measure;
          }
      return von_mises;
    }



    template <int dim>
    SampleFlowMeasures
    FluidModel<dim>::sample_flow_measures() const
    {
      const FEValuesExtractors::Vector velocity(0);
      const FEValuesExtractors::Scalar pressure(dim);
      FEValues<dim>                    flow_values(mapping,
                                flow_fe,
                                quadrature,
                                update_values | update_quadrature_points |
                                  update_JxW_values);
      FEValues<dim>                    scalar_values(mapping,
                                  scalar_space.fe(),
                                  quadrature,
                                  update_values);
      const unsigned int               n_q = quadrature.size();
      std::vector<double>              pressures(n_q), level_set(n_q);
      std::vector<Tensor<1, dim>>      velocities(n_q);
      const double                     eps = smoothing_width();
      double pressure_integral = 0, measure = 0, speed = 0;
      double velocity_integral = 0, volume = 0;
      for (const auto &cell : flow_dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            flow_values.reinit(cell);
            scalar_values.reinit(
              same_cell<dim>(cell, scalar_space.dof_handler()));
            scalar_values.get_function_values(fields.level_set, level_set);
            flow_values[velocity].get_function_values(flow_solution,
                                                      velocities);
            flow_values[pressure].get_function_values(flow_solution, pressures);
            for (unsigned int q = 0; q < n_q; ++q)
              {
                // The mean over the sample clear of its smoothed surface,
                // where the pressure ramps down to the ambient one.
                const double inside = (level_set[q] <= -eps ? 1. : 0.);
                const double JxW =
                  flow_values.JxW(q) * context.geometry.measure_weight(
                                         flow_values.quadrature_point(q));
                pressure_integral += inside * pressures[q] * JxW;
                measure += inside * JxW;
                if (level_set[q] < 0)
                  {
                    speed = std::max(speed, velocities[q].norm());
                    velocity_integral += velocities[q][dim - 1] * JxW;
                    volume += JxW;
                  }
              }
          }
      const MPI_Comm comm = context.mpi_communicator;
      measure             = Utilities::MPI::sum(measure, comm);
      volume              = Utilities::MPI::sum(volume, comm);
      SampleFlowMeasures result;
      if (measure > 0)
        result.mean_pressure =
          Utilities::MPI::sum(pressure_integral, comm) / measure;
      if (volume > 0)
        result.mean_vertical_velocity =
          Utilities::MPI::sum(velocity_integral, comm) / volume;
      result.largest_speed = Utilities::MPI::max(speed, comm);
      return result;
    }



    template <int dim>
    double
    FluidModel<dim>::section_force() const
    {
      // The paper's eq. 21 integrates n . sigma n over the contact surface.
      // With creeping flow, no body force and no surface tension the upper
      // half of the box is in equilibrium under the plate, the open faces
      // (traction free), the symmetry planes (no shear) and the mid-plane
      // section, so the same force crosses the section x_(dim-1) = 0; there
      // the sample is resolved (at the plate the stress is smeared over the
      // cut cells).  This integrates -sigma_zz over the whole section,
      // sample and ambient medium, with sigma = -p I + tau at the end of
      // the step: an independent check of the reaction in `force`.
      const FEValuesExtractors::Vector velocity(0);
      const FEValuesExtractors::Scalar pressure(dim);
      const QGauss<dim - 1>            section_quadrature(3);
      FEFaceValues<dim>                flow_values(mapping,
                                    flow_fe,
                                    section_quadrature,
                                    update_values | update_gradients |
                                      update_quadrature_points |
                                      update_JxW_values);
      FEFaceValues<dim>                scalar_values(mapping,
                                      scalar_space.fe(),
                                      section_quadrature,
                                      update_values);
      const unsigned int               n_q = section_quadrature.size();
      std::vector<double>              pressures(n_q);
      std::vector<Tensor<2, dim>>      gradients(n_q);
      std::vector<Tensor<1, dim>>      velocities(n_q);
      const bool axisymmetric = context.geometry.is_axisymmetric();
      ScalarValuesAtPoints<dim> scalars(n_q, axisymmetric);
      const double              eps       = smoothing_width();
      const double              tolerance = 1e-6 * minimal_cell_size;
      const unsigned int        z         = dim - 1;

      double force = 0;
      for (const auto &cell : flow_dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() && cell->center()[z] > -tolerance)
          for (const unsigned int f : cell->face_indices())
            {
              // Each section face once: from the cell above it.
              const auto face = cell->face(f);
              if (std::abs(face->center()[z]) > tolerance ||
                  std::abs(face->vertex(0)[z] - face->center()[z]) > tolerance)
                continue;
              flow_values.reinit(cell, f);
              scalar_values.reinit(same_cell<dim>(cell,
                                                  scalar_space.dof_handler()),
                                   f);
              scalars.evaluate(scalar_values, fields);
              flow_values[velocity].get_function_gradients(flow_solution,
                                                           gradients);
              flow_values[velocity].get_function_values(flow_solution,
                                                        velocities);
              flow_values[pressure].get_function_values(flow_solution,
                                                        pressures);
              for (unsigned int q = 0; q < n_q; ++q)
                {
                  const Point<dim> &x = flow_values.quadrature_point(q);
                  const double      H =
                    smoothed_heaviside(-scalars.level_set[q], eps);
                  const double hoop_rate =
                    axisymmetric ? velocities[q][0] / x[0] : 0.;
                  const SymmetricTensor<2, 3> D =
                    symmetrize(embedded<dim>(gradients[q], hoop_rate));
                  const SymmetricTensor<2, 3> tau =
                    H * law.extra_stress(D, scalars.tensors(q)) +
                    (1 - H) * 2 * parameters.ambient_viscosity * D;
                  force -= (tau[z][z] - pressures[q]) * flow_values.JxW(q) *
                           context.geometry.measure_weight(x);
                }
            }
      return context.geometry.force_factor() *
             Utilities::MPI::sum(force, context.mpi_communicator);
    }



    template class FluidModel<2>;
    template class FluidModel<3>;
  } // namespace Fluid
} // namespace Spheroid
