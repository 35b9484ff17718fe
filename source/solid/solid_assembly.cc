// Assembly of the solid's Newton system and the updates of its history.
//
// Unknowns: displacement u (Q2) and pressure p (Q1) on the reference mesh.
// With F = I + Grad u, J = det F, spatial shape gradients g_i = Grad N_i F^-1
// and the Kirchhoff stress tau of ViscoelasticLaw, the residuals are
//   R_u = int tau : grad delta_u dV  - int t_contact . delta_u dA,
//   R_p = -int delta_p ((J - 1) + p / kappa) dV,
// and the consistent tangent of R_u is the law's isotropic spatial modulus
// 2 (mu_eff + pJ) I4 - pJ I (x) I plus the geometric term grad du tau grad dv
// (ViscoelasticLaw::add_tangent_block).
//
// The law always sees a 3D deformation gradient.  In 2D its third direction
// is the out-of-plane one: F_zz = 1 in plane strain; in an axisymmetric
// scene (x_0 = r) it is the hoop direction with F_thth = r/R, where a test
// function N e_r has the spatial hoop gradient N/r, and every integral
// carries the weight 2 pi R of SampleGeometry::measure_weight.
// See doc/solid-model.md.

#include <deal.II/base/work_stream.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/filtered_iterator.h>

#include <spheroid/core/embedded_tensors.h>
#include <spheroid/core/von_mises.h>
#include <spheroid/solid/solid_model.h>

#include <algorithm>
#include <array>

namespace Spheroid
{
  namespace Solid
  {
    using namespace dealii;

    namespace
    {
      /// F_thth = r/R at quadrature point @p q in an axisymmetric scene, 1
      /// (F_zz of plane strain) otherwise.
      template <int dim>
      double
      hoop_stretch(const bool                         axisymmetric,
                   const FEValues<dim>               &fe_values,
                   const std::vector<Tensor<1, dim>> &displacements,
                   const unsigned int                 q)
      {
        if (!axisymmetric)
          return 1;
        const double R = fe_values.quadrature_point(q)[0];
        return (R + displacements[q][0]) / R;
      }
    } // namespace



    template <int dim>
    struct SolidModel<dim>::ScratchData
    {
      ScratchData(const Mapping<dim>        &mapping,
                  const FiniteElement<dim>  &fe,
                  const Quadrature<dim>     &quadrature,
                  const Quadrature<dim - 1> &face_quadrature)
        : fe_values(mapping,
                    fe,
                    quadrature,
                    update_values | update_gradients |
                      update_quadrature_points | update_JxW_values)
        , fe_face_values(mapping,
                         fe,
                         face_quadrature,
                         update_values | update_quadrature_points |
                           update_JxW_values)
        , displacement_gradients(quadrature.size())
        , displacements(quadrature.size())
        , pressures(quadrature.size())
        , face_displacements(face_quadrature.size())
        , old_face_displacements(face_quadrature.size())
        , components(fe.n_dofs_per_cell())
        , node_dofs(fe.base_element(0).n_dofs_per_cell())
        , node_gradients(node_dofs.size())
        , node_stress_gradients(node_dofs.size())
        , node_hoop_gradients(node_dofs.size())
        , pressure_values(0)
      {
        for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
          {
            const auto [component, index] = fe.system_to_component_index(i);
            components[i]                 = component;
            if (component < dim)
              node_dofs[index][component] = i;
            else
              pressure_dofs.push_back(i);
          }
        pressure_values.resize(pressure_dofs.size());
      }

      ScratchData(const ScratchData &other)
        : ScratchData(other.fe_values.get_mapping(),
                      other.fe_values.get_fe(),
                      other.fe_values.get_quadrature(),
                      other.fe_face_values.get_quadrature())
      {}

      FEValues<dim>               fe_values;
      FEFaceValues<dim>           fe_face_values;
      std::vector<Tensor<2, dim>> displacement_gradients;
      std::vector<Tensor<1, dim>> displacements;
      std::vector<double>         pressures;
      std::vector<Tensor<1, dim>> face_displacements;
      std::vector<Tensor<1, dim>> old_face_displacements;
      /// Vector component of each shape function (dim = pressure).
      std::vector<unsigned int> components;
      /// The displacement shape functions of node I are node_dofs[I][0..dim):
      /// they share one scalar shape function, so the kernel works on nodes.
      std::vector<std::array<unsigned int, dim>> node_dofs;
      std::vector<unsigned int>                  pressure_dofs;
      /// Per quadrature point: spatial gradient g_I = Grad N_I F^-1 of each
      /// node's scalar shape function, tau g_I, and the pressure shape values.
      std::vector<Tensor<1, dim>> node_gradients;
      std::vector<Tensor<1, dim>> node_stress_gradients;
      /// Axisymmetric: spatial hoop gradient N_I / r of N_I e_r.
      std::vector<double> node_hoop_gradients;
      std::vector<double> pressure_values;
      /// Displacement shape functions that live on the current face.
      std::vector<unsigned int> face_dofs;
    };



    template <int dim>
    struct SolidModel<dim>::CopyData
    {
      explicit CopyData(const unsigned int dofs_per_cell)
        : cell_matrix(dofs_per_cell, dofs_per_cell)
        , cell_rhs(dofs_per_cell)
        , dof_indices(dofs_per_cell)
      {}

      FullMatrix<double>                   cell_matrix;
      dealii::Vector<double>               cell_rhs;
      std::vector<types::global_dof_index> dof_indices;
      StateMeasures                        measures;
    };



    template <int dim>
    void
    SolidModel<dim>::assemble_one_cell(const CellIterator &cell,
                                       ScratchData        &scratch,
                                       CopyData           &copy,
                                       const bool          with_matrix) const
    {
      const FEValuesExtractors::Vector displacement(0);
      const FEValuesExtractors::Scalar pressure(dim);
      const unsigned int               n_dofs = fe.n_dofs_per_cell();

      copy.cell_matrix = 0;
      copy.cell_rhs    = 0;
      copy.measures    = StateMeasures();
      cell->get_dof_indices(copy.dof_indices);

      scratch.fe_values.reinit(cell);
      scratch.fe_values[displacement].get_function_gradients(
        solution, scratch.displacement_gradients);
      scratch.fe_values[pressure].get_function_values(solution,
                                                      scratch.pressures);
      const bool axisymmetric = context.geometry.is_axisymmetric();
      if (axisymmetric)
        scratch.fe_values[displacement].get_function_values(
          solution, scratch.displacements);

      const std::vector<std::shared_ptr<const QuadraturePointHistory<dim>>>
        point_history = history.get_data(cell);

      const unsigned int n_nodes  = scratch.node_dofs.size();
      const double weight_density = context.physics.buoyant_weight_density();
      for (const unsigned int q : scratch.fe_values.quadrature_point_indices())
        {
          const Point<dim> &X = scratch.fe_values.quadrature_point(q);
          // Gauss points lie inside the cells, so R > 0 even next to the
          // axis; r is the current radius (axisymmetric only).
          const double         stretch = hoop_stretch(axisymmetric,
                                              scratch.fe_values,
                                              scratch.displacements,
                                              q);
          const double         r       = X[0] * stretch;
          const Tensor<2, dim> F =
            unit_symmetric_tensor<dim>() + scratch.displacement_gradients[q];
          const Tensor<2, 3> F_3d = embedded<dim>(F, stretch);
          const double       J    = determinant(F_3d);
          if (!(J > 0))
            {
              copy.measures.valid = false;
              return;
            }
          const Tensor<2, dim>        F_inv = invert(F);
          const double                p     = scratch.pressures[q];
          const double                pJ    = p * J;
          const SymmetricTensor<2, 3> tau_3d =
            law.kirchhoff_stress(F_3d, p, point_history[q]->state);
          const SymmetricTensor<2, dim> tau      = leading_block<dim>(tau_3d);
          const double                  tau_hoop = tau_3d[2][2];
          const double                  JxW =
            scratch.fe_values.JxW(q) * context.geometry.measure_weight(X);
          copy.measures.volume += J * JxW;
          // Gravity, a dead load per reference volume (rho_0 dV_0 = rho dv).
          if (weight_density != 0)
            for (unsigned int I = 0; I < n_nodes; ++I)
              copy.cell_rhs(scratch.node_dofs[I][dim - 1]) -=
                weight_density *
                scratch.fe_values.shape_value(scratch.node_dofs[I][0], q) * JxW;

          for (unsigned int I = 0; I < n_nodes; ++I)
            {
              const unsigned int i = scratch.node_dofs[I][0];
              scratch.node_gradients[I] =
                scratch.fe_values.shape_grad(i, q) * F_inv;
              scratch.node_stress_gradients[I] =
                tau * scratch.node_gradients[I];
              scratch.node_hoop_gradients[I] =
                axisymmetric ? scratch.fe_values.shape_value(i, q) / r : 0;
            }
          for (unsigned int P = 0; P < scratch.pressure_dofs.size(); ++P)
            scratch.pressure_values[P] =
              scratch.fe_values.shape_value(scratch.pressure_dofs[P], q);

          const double constraint = law.pressure_constraint(J, p);
          for (unsigned int I = 0; I < n_nodes; ++I)
            {
              for (unsigned int a = 0; a < dim; ++a)
                copy.cell_rhs(scratch.node_dofs[I][a]) -=
                  scratch.node_stress_gradients[I][a] * JxW;
              copy.cell_rhs(scratch.node_dofs[I][0]) -=
                tau_hoop * scratch.node_hoop_gradients[I] * JxW;
            }
          for (unsigned int P = 0; P < scratch.pressure_dofs.size(); ++P)
            copy.cell_rhs(scratch.pressure_dofs[P]) +=
              scratch.pressure_values[P] * constraint * JxW;
          if (!with_matrix)
            continue;

          // Displacement block, node pair by node pair (K <= I; the rest by
          // symmetry below), from the law's tangent.
          for (unsigned int I = 0; I < n_nodes; ++I)
            {
              const Tensor<1, dim> &gI  = scratch.node_gradients[I];
              const Tensor<1, dim> &tgI = scratch.node_stress_gradients[I];
              const double          hI  = scratch.node_hoop_gradients[I];
              const auto           &dI  = scratch.node_dofs[I];
              for (unsigned int K = 0; K <= I; ++K)
                {
                  const auto    &dK = scratch.node_dofs[K];
                  Tensor<2, dim> block;
                  law.add_tangent_block(gI,
                                        tgI,
                                        hI,
                                        scratch.node_gradients[K],
                                        scratch.node_hoop_gradients[K],
                                        pJ,
                                        tau_hoop,
                                        JxW,
                                        block);
                  for (unsigned int a = 0; a < dim; ++a)
                    for (unsigned int b = 0; b < dim; ++b)
                      copy.cell_matrix(dI[a], dK[b]) += block[a][b];
                }
              // Displacement-pressure coupling: -J div(delta_u) delta_p.
              for (unsigned int P = 0; P < scratch.pressure_dofs.size(); ++P)
                {
                  const double coupling = -J * scratch.pressure_values[P] * JxW;
                  for (unsigned int a = 0; a < dim; ++a)
                    copy.cell_matrix(scratch.pressure_dofs[P], dI[a]) +=
                      coupling * gI[a];
                  copy.cell_matrix(scratch.pressure_dofs[P], dI[0]) +=
                    coupling * hI;
                }
            }
          for (unsigned int P = 0; P < scratch.pressure_dofs.size(); ++P)
            for (unsigned int Q = 0; Q <= P; ++Q)
              copy.cell_matrix(scratch.pressure_dofs[P],
                               scratch.pressure_dofs[Q]) -=
                law.inverse_volumetric_modulus * scratch.pressure_values[P] *
                scratch.pressure_values[Q] * JxW;
        }

      // Fill the upper part from the lower one, where "lower" orders the
      // displacement nodes first and the pressure dofs after them.
      if (with_matrix)
        {
          std::vector<unsigned int> order(n_dofs);
          for (unsigned int I = 0; I < scratch.node_dofs.size(); ++I)
            for (unsigned int a = 0; a < dim; ++a)
              order[scratch.node_dofs[I][a]] = I;
          for (unsigned int P = 0; P < scratch.pressure_dofs.size(); ++P)
            order[scratch.pressure_dofs[P]] = scratch.node_dofs.size() + P;
          for (unsigned int i = 0; i < n_dofs; ++i)
            for (unsigned int j = 0; j < n_dofs; ++j)
              if (order[i] < order[j])
                copy.cell_matrix(i, j) = copy.cell_matrix(j, i);
        }

      add_plate_terms(cell, scratch, copy, with_matrix);
    }



    template <int dim>
    void
    SolidModel<dim>::add_plate_terms(const CellIterator &cell,
                                     ScratchData        &scratch,
                                     CopyData           &copy,
                                     const bool          with_matrix) const
    {
      const FEValuesExtractors::Vector displacement(0);
      const unsigned int               n_dofs = fe.n_dofs_per_cell();
      // Rigid plates act on the free surface.
      if (plates.plates.empty() || !cell->at_boundary())
        return;
      const bool sticking =
        (context.contact.friction == Contact::Friction::sticking);
      for (const unsigned int f : cell->face_indices())
        if (cell->face(f)->at_boundary() &&
            cell->face(f)->boundary_id() == Geometry::BoundaryId::free_surface)
          {
            scratch.fe_face_values.reinit(cell, f);
            scratch.fe_face_values[displacement].get_function_values(
              solution, scratch.face_displacements);
            if (sticking)
              scratch.fe_face_values[displacement].get_function_values(
                old_solution, scratch.old_face_displacements);
            const auto surface = surface_history.get_data(cell);
            // Only the displacement shape functions of this face see the
            // plate.
            scratch.face_dofs.clear();
            for (unsigned int i = 0; i < n_dofs; ++i)
              if (scratch.components[i] < dim && fe.has_support_on_face(i, f))
                scratch.face_dofs.push_back(i);
            const unsigned int n_face_q = face_quadrature.size();

            for (const unsigned int q :
                 scratch.fe_face_values.quadrature_point_indices())
              {
                const Point<dim> X = scratch.fe_face_values.quadrature_point(q);
                const Point<dim> x = X + scratch.face_displacements[q];
                Point<dim>       anchor;
                if (sticking)
                  {
                    const auto &point = *surface[f * n_face_q + q];
                    anchor            = point.has_anchor ?
                                          point.anchor :
                                          X + scratch.old_face_displacements[q];
                  }
                const double JxW = scratch.fe_face_values.JxW(q) *
                                   context.geometry.measure_weight(X);
                for (const Contact::RigidPlate &plate : plates.plates)
                  {
                    const Contact::ContactResponse<dim> response =
                      Contact::plate_contact_response(plate,
                                                      x,
                                                      anchor,
                                                      normal_penalty,
                                                      context.contact.friction);
                    copy.measures.max_penetration =
                      std::max(copy.measures.max_penetration,
                               response.penetration);
                    if (!response.in_contact)
                      continue;
                    copy.measures.plate_forces.add(
                      plate,
                      plates,
                      Contact::plate_load(plate, response) * JxW);
                    if (plate.side == plates.upper.side)
                      copy.measures.contact_area += JxW;
                    for (const unsigned int i : scratch.face_dofs)
                      {
                        const unsigned int ci = scratch.components[i];
                        const double       phi_i =
                          scratch.fe_face_values.shape_value(i, q);
                        copy.cell_rhs(i) += response.traction[ci] * phi_i * JxW;
                        if (!with_matrix)
                          continue;
                        for (const unsigned int j : scratch.face_dofs)
                          {
                            const unsigned int cj = scratch.components[j];
                            if (response.stiffness[ci][cj] == 0)
                              continue;
                            copy.cell_matrix(i, j) -=
                              response.stiffness[ci][cj] * phi_i *
                              scratch.fe_face_values.shape_value(j, q) * JxW;
                          }
                      }
                  }
              }
          }
    }



    template <int dim>
    void
    SolidModel<dim>::assemble(const bool with_matrix)
    {
      dealii::TimerOutput::Scope scope(context.timer,
                                       with_matrix ? "assemble tangent" :
                                                     "assemble residual");
      if (with_matrix)
        system_matrix = 0;
      system_rhs = 0;
      measures   = StateMeasures();

      using Iterator = FilteredIterator<CellIterator>;
      auto worker =
        [&](const CellIterator &cell, ScratchData &scratch, CopyData &copy) {
          assemble_one_cell(cell, scratch, copy, with_matrix);
        };
      auto copier = [&](const CopyData &copy) {
        measures.valid &= copy.measures.valid;
        measures.plate_forces.upper += copy.measures.plate_forces.upper;
        measures.plate_forces.lower += copy.measures.plate_forces.lower;
        measures.contact_area += copy.measures.contact_area;
        measures.volume += copy.measures.volume;
        measures.max_penetration =
          std::max(measures.max_penetration, copy.measures.max_penetration);
        if (!copy.measures.valid)
          return;
        if (with_matrix)
          constraints.distribute_local_to_global(copy.cell_matrix,
                                                 copy.cell_rhs,
                                                 copy.dof_indices,
                                                 system_matrix,
                                                 system_rhs);
        else
          constraints.distribute_local_to_global(copy.cell_rhs,
                                                 copy.dof_indices,
                                                 system_rhs);
      };

      WorkStream::run(Iterator(IteratorFilters::LocallyOwnedCell(),
                               dof_handler.begin_active()),
                      Iterator(IteratorFilters::LocallyOwnedCell(),
                               dof_handler.end()),
                      worker,
                      copier,
                      ScratchData(mapping, fe, quadrature, face_quadrature),
                      CopyData(fe.n_dofs_per_cell()));

      if (with_matrix)
        system_matrix.compress(VectorOperation::add);
      system_rhs.compress(VectorOperation::add);

      const MPI_Comm comm = context.mpi_communicator;
      measures.valid = Utilities::MPI::min(measures.valid ? 1 : 0, comm) == 1;
      measures.plate_forces = measures.plate_forces.summed(comm);
      measures.volume       = Utilities::MPI::sum(measures.volume, comm);
      measures.contact_area = Utilities::MPI::sum(measures.contact_area, comm);
      measures.max_penetration =
        Utilities::MPI::max(measures.max_penetration, comm);
      if (with_matrix)
        tangent_contact_area = measures.contact_area;
    }



    template <int dim>
    Contact::PlateForces
    SolidModel<dim>::plate_forces() const
    {
      ScratchData          scratch(mapping, fe, quadrature, face_quadrature);
      CopyData             copy(fe.n_dofs_per_cell());
      Contact::PlateForces forces;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() && cell->at_boundary())
          {
            copy.cell_rhs = 0;
            copy.measures = StateMeasures();
            add_plate_terms(cell, scratch, copy, false);
            forces.upper += copy.measures.plate_forces.upper;
            forces.lower += copy.measures.plate_forces.lower;
          }
      return forces.summed(context.mpi_communicator);
    }



    template <int dim>
    std::vector<ViscoelasticState<3>>
    SolidModel<dim>::updated_states(const Vector             &displacement,
                                    const ViscoelasticLaw<3> &step_law,
                                    const int                 entry,
                                    const double              state_shift) const
    {
      const FEValuesExtractors::Vector  displacement_part(0);
      FEValues<dim>                     fe_values(mapping,
                              fe,
                              quadrature,
                              update_values | update_gradients |
                                update_quadrature_points);
      std::vector<Tensor<2, dim>>       gradients(quadrature.size());
      std::vector<Tensor<1, dim>>       displacements(quadrature.size());
      std::vector<ViscoelasticState<3>> states;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            fe_values[displacement_part].get_function_gradients(displacement,
                                                                gradients);
            fe_values[displacement_part].get_function_values(displacement,
                                                             displacements);
            const auto point_history = history.get_data(cell);
            for (const unsigned int q : fe_values.quadrature_point_indices())
              {
                const Tensor<2, dim> F =
                  unit_symmetric_tensor<dim>() + gradients[q];
                const ViscoelasticState<3> &stored = point_history[q]->state;
                states.push_back(step_law.updated_state(
                  embedded<dim>(F,
                                hoop_stretch(context.geometry.is_axisymmetric(),
                                             fe_values,
                                             displacements,
                                             q)),
                  entry < 0 ?
                    stored :
                    add_scaled(stored,
                               state_shift,
                               state_derivatives[states.size()][entry])));
              }
          }
      return states;
    }



    template <int dim>
    void
    SolidModel<dim>::update_history()
    {
      const FEValuesExtractors::Vector displacement(0);
      FEFaceValues<dim>                fe_face_values(
        mapping, fe, face_quadrature, update_values | update_quadrature_points);
      std::vector<Tensor<1, dim>> face_u(face_quadrature.size());
      std::vector<Tensor<1, dim>> face_u_old(face_quadrature.size());
      const bool                  sticking =
        (context.contact.friction == Contact::Friction::sticking);
      const unsigned int n_entries = old_solution_derivatives.size();
      std::vector<std::vector<Tensor<1, dim>>> face_du_old(
        n_entries, std::vector<Tensor<1, dim>>(face_quadrature.size()));
      std::vector<Vector> du_old;
      if (sticking)
        for (const Vector &derivative : old_solution_derivatives)
          {
            du_old.emplace_back(locally_owned_dofs,
                                locally_relevant_dofs,
                                context.mpi_communicator);
            du_old.back() = derivative;
          }

      const std::vector<ViscoelasticState<3>> states =
        updated_states(solution, law, -1, 0);
      std::size_t next_state = 0;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            for (const auto &stored : history.get_data(cell))
              stored->state = states[next_state++];

            if (!sticking || !cell->at_boundary())
              continue;
            // A surface point in contact keeps the anchor it had, or takes
            // its position at the start of the step; one that left the
            // plates loses it.
            const auto surface = surface_history.get_data(cell);
            for (const unsigned int f : cell->face_indices())
              if (cell->face(f)->at_boundary() &&
                  cell->face(f)->boundary_id() ==
                    Geometry::BoundaryId::free_surface)
                {
                  fe_face_values.reinit(cell, f);
                  fe_face_values[displacement].get_function_values(solution,
                                                                   face_u);
                  fe_face_values[displacement].get_function_values(old_solution,
                                                                   face_u_old);
                  for (unsigned int k = 0; k < n_entries; ++k)
                    fe_face_values[displacement].get_function_values(
                      du_old[k], face_du_old[k]);
                  for (const unsigned int q :
                       fe_face_values.quadrature_point_indices())
                    {
                      auto &point = *surface[f * face_quadrature.size() + q];
                      const Point<dim> X = fe_face_values.quadrature_point(q);
                      bool             in_contact = false;
                      for (const auto &plate : plates.plates)
                        in_contact |= plate.penetration(X + face_u[q]) > 0;
                      point.anchor_derivatives.resize(n_entries);
                      if (in_contact && !point.has_anchor)
                        {
                          point.anchor = X + face_u_old[q];
                          for (unsigned int k = 0; k < n_entries; ++k)
                            point.anchor_derivatives[k] = face_du_old[k][q];
                        }
                      if (!in_contact)
                        for (auto &derivative : point.anchor_derivatives)
                          derivative = 0;
                      point.has_anchor = in_contact;
                    }
                }
          }
    }



    template <int dim>
    std::vector<double>
    SolidModel<dim>::cell_von_mises_stress() const
    {
      const FEValuesExtractors::Vector displacement(0);
      const FEValuesExtractors::Scalar pressure(dim);
      FEValues<dim>                    fe_values(mapping,
                              fe,
                              quadrature,
                              update_values | update_gradients |
                                update_quadrature_points | update_JxW_values);
      std::vector<Tensor<2, dim>>      gradients(quadrature.size());
      std::vector<Tensor<1, dim>>      displacements(quadrature.size());
      std::vector<double>              pressures(quadrature.size());
      std::vector<double> von_mises(context.triangulation.n_active_cells(), 0);

      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            fe_values[displacement].get_function_gradients(solution, gradients);
            fe_values[pressure].get_function_values(solution, pressures);
            fe_values[displacement].get_function_values(solution,
                                                        displacements);
            const auto point_history = history.get_data(cell);
            double     integral = 0, measure = 0;
            for (const unsigned int q : fe_values.quadrature_point_indices())
              {
                const Tensor<2, 3> F =
                  embedded<dim>(Tensor<2, dim>(unit_symmetric_tensor<dim>() +
                                               gradients[q]),
                                hoop_stretch(context.geometry.is_axisymmetric(),
                                             fe_values,
                                             displacements,
                                             q));
                const SymmetricTensor<2, 3> sigma =
                  law.kirchhoff_stress(F,
                                       pressures[q],
                                       point_history[q]->state) /
                  determinant(F);
                // The 3D stress is complete: no out-of-plane stress to add.
                integral += von_mises_stress(sigma) * fe_values.JxW(q);
                measure += fe_values.JxW(q);
              }
            von_mises[cell->active_cell_index()] = integral / measure;
          }
      return von_mises;
    }



    template class SolidModel<2>;
    template class SolidModel<3>;
  } // namespace Solid
} // namespace Spheroid
