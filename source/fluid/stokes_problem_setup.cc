// The fluid's Stokes problem: its DoFs, block layout and constraints, and
// the transfer of the flow to a new mesh or a checkpoint.

#include <deal.II/base/utilities.h>
#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_dgp.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/lac/block_sparsity_pattern.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>
#include <deal.II/numerics/vector_tools.h>

#include <spheroid/fluid/stokes_problem.h>

#include <cmath>

namespace Spheroid
{
  namespace Fluid
  {
    using namespace dealii;

    namespace
    {
      /// The pressure's finite element of Fluid solver/Pressure element.
      template <int dim>
      std::unique_ptr<FiniteElement<dim>>
      pressure_element(const bool discontinuous)
      {
        if (discontinuous)
          return std::make_unique<FE_DGP<dim>>(1);
        return std::make_unique<FE_Q<dim>>(1);
      }

      /// Whether the cut cells' ambient sides get a pressure of their own
      /// (cut-cell integration, which needs the discontinuous pressure and
      /// the direct solver).
      bool
      with_pressure_jump(const FluidSolverParameters &parameters)
      {
        return parameters.cut_cell_integration;
      }

      /// A velocity field as the flow system's function (pressure 0).
      template <int dim>
      class FlowFromVelocity : public Function<dim>
      {
      public:
        FlowFromVelocity(const Function<dim> &velocity,
                         const unsigned int   n_components)
          : Function<dim>(n_components)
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
    StokesProblem<dim>::StokesProblem(const SimulationContext<dim> &context,
                                      const FluidSolverParameters  &parameters,
                                      const FluidLaw<3>            &law,
                                      const Mapping<dim>           &mapping,
                                      const ScalarSpace<dim> &scalar_space)
      : context(context)
      , parameters(parameters)
      , law(law)
      , mapping(mapping)
      , scalar_space(scalar_space)
      , fe(FE_Q<dim>(2),
           dim,
           *pressure_element<dim>(parameters.discontinuous_pressure),
           1,
           FE_DGP<dim>(0),
           with_pressure_jump(parameters) ? 1 : 0)
      , dofs(context.triangulation)
      , quadrature(3)
      , ambient_forcing(context.contact.friction)
      , surface_tension(context.physics.surface_tension)
      , surface_contact(context.contact.friction)
      , direct_solver(parameters.direct_solver,
                      "Fluid solver/Direct solver",
                      parameters.metis_ordering)
      , iterative_solver(parameters.stokes_tolerance,
                         parameters.max_stokes_iterations)
    {
      const PhysicsParameters &physics = context.physics;
      bulk_terms.push_back(std::make_unique<ViscoelasticStokesTerm<dim>>(
        law, parameters.ambient_viscosity));
      if (physics.inertia)
        bulk_terms.push_back(
          std::make_unique<InertiaTerm<dim>>(physics.sample_density,
                                             physics.ambient_density));
      if (physics.buoyant_weight_density() != 0)
        bulk_terms.push_back(std::make_unique<SampleWeightTerm<dim>>(
          physics.buoyant_weight_density()));
    }



    template <int dim>
    void
    StokesProblem<dim>::setup()
    {
      // The solver first: its factors refer to the old matrix and vectors.
      direct_solver.reset();
      const MPI_Comm comm = context.mpi_communicator;
      dofs.distribute_dofs(fe);

      // The layout: the iterative solver works on a velocity and a
      // pressure block, numbered component-wise.
      const unsigned int        n_components = fe.n_components();
      std::vector<unsigned int> block_of_component(n_components, 0);
      if (parameters.iterative_stokes)
        {
          for (unsigned int c = dim; c < n_components; ++c)
            block_of_component[c] = 1;
          DoFRenumbering::component_wise(dofs, block_of_component);
        }
      const std::vector<types::global_dof_index> dofs_per_block =
        DoFTools::count_dofs_per_fe_component(dofs, false, block_of_component);
      const IndexSet all_owned = dofs.locally_owned_dofs();
      IndexSet       all_relevant;
      DoFTools::extract_locally_relevant_dofs(dofs, all_relevant);
      owned.clear();
      relevant.clear();
      types::global_dof_index start = 0;
      for (const types::global_dof_index n : dofs_per_block)
        {
          owned.push_back(all_owned.get_view(start, start + n));
          relevant.push_back(all_relevant.get_view(start, start + n));
          start += n;
        }

      // Symmetry planes: no flow through them; the other faces are open
      // (traction free).
      constraints.clear();
      constraints.reinit(all_relevant);
      DoFTools::make_hanging_node_constraints(dofs, constraints);
      for (unsigned int d = 0; d < dim; ++d)
        if (context.geometry.has_symmetry_plane(d))
          {
            ComponentMask mask(n_components, false);
            mask.set(d, true);
            VectorTools::interpolate_boundary_values(
              mapping,
              dofs,
              Geometry::BoundaryId::symmetry_plane(d),
              Functions::ZeroFunction<dim>(n_components),
              constraints,
              mask);
          }
      anchor_free_translations(all_relevant);
      constraints.close();

      TrilinosWrappers::BlockSparsityPattern sparsity(owned,
                                                      owned,
                                                      relevant,
                                                      comm);
      DoFTools::make_sparsity_pattern(dofs,
                                      sparsity,
                                      constraints,
                                      false,
                                      Utilities::MPI::this_mpi_process(comm));
      sparsity.compress();
      matrix.reinit(sparsity);
      bulk_matrix.reinit(sparsity);
      rhs.reinit(owned, comm);
      bulk_rhs.reinit(owned, comm);
      owned_solution.reinit(owned, comm);
      current.reinit(owned, relevant, comm);
      old.reinit(owned, relevant, comm);

      if (parameters.iterative_stokes)
        {
          ComponentMask velocity(n_components, false);
          for (unsigned int d = 0; d < dim; ++d)
            velocity.set(d, true);
          std::vector<std::vector<bool>> constant_modes;
          DoFTools::extract_constant_modes(dofs, velocity, constant_modes);
          iterative_solver.reinit(owned[0], owned[1], constant_modes, comm);
        }
    }



    template <int dim>
    void
    StokesProblem<dim>::anchor_free_translations(const IndexSet &relevant_dofs)
    {
      // Without plates and with open (traction-free) box faces, a uniform
      // translation of the box's whole content along a direction without a
      // symmetry plane costs nothing: the Stokes system is singular, and a
      // direct solver returns an arbitrary drift.  The symmetric sample's
      // velocity along x_d vanishes on the plane x_d = 0, so one velocity
      // DoF in that plane, the farthest from the sample, is held at zero:
      // that fixes the translation and leaves the symmetric flow alone.
      if (context.geometry.shape().between_plates())
        return;
      const MPI_Comm                       comm = context.mpi_communicator;
      const FiniteElement<dim>            &velocity_fe = fe.base_element(0);
      std::vector<types::global_dof_index> dof_indices(fe.n_dofs_per_cell());
      for (unsigned int d = 0; d < dim; ++d)
        {
          if (context.geometry.has_symmetry_plane(d))
            continue;
          // The candidate of this rank: the largest distance from the
          // origin, then the smallest index.
          double                  farthest = -1;
          types::global_dof_index chosen   = numbers::invalid_dof_index;
          for (const auto &cell : dofs.active_cell_iterators())
            if (cell->is_locally_owned())
              {
                cell->get_dof_indices(dof_indices);
                const double tolerance = 1e-8 * cell->diameter();
                for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
                  {
                    const auto [component, index] =
                      fe.system_to_component_index(i);
                    if (component != d)
                      continue;
                    const Point<dim> x = mapping.transform_unit_to_real_cell(
                      cell, velocity_fe.unit_support_point(index));
                    if (std::abs(x[d]) > tolerance)
                      continue;
                    const double r = x.norm();
                    if (r > farthest * (1 + 1e-12) ||
                        (r > farthest * (1 - 1e-12) && dof_indices[i] < chosen))
                      {
                        farthest = std::max(farthest, r);
                        chosen   = dof_indices[i];
                      }
                  }
              }
          const double largest = Utilities::MPI::max(farthest, comm);
          const types::global_dof_index anchor =
            Utilities::MPI::min(farthest >= largest * (1 - 1e-12) ?
                                  chosen :
                                  numbers::invalid_dof_index,
                                comm);
          AssertThrow(anchor != numbers::invalid_dof_index, ExcInternalError());
          if (relevant_dofs.is_element(anchor) &&
              !constraints.is_constrained(anchor))
            constraints.add_line(anchor);
        }
    }



    template <int dim>
    FlowVector
    StokesProblem<dim>::owned_vector() const
    {
      return FlowVector(owned, context.mpi_communicator);
    }



    template <int dim>
    void
    StokesProblem<dim>::set_velocity(const Function<dim> &velocity)
    {
      AssertDimension(velocity.n_components, dim);
      VectorTools::interpolate(mapping,
                               dofs,
                               FlowFromVelocity<dim>(velocity,
                                                     fe.n_components()),
                               owned_solution);
      current = owned_solution;
    }



    template <int dim>
    void
    StokesProblem<dim>::prepare_for_mesh_change()
    {
      // The flows of t_n+1 (the next step's first iterate) and t_n (with
      // inertia, its old velocity).
      transfer = std::make_unique<Transfer>(dofs);
      transfer->prepare_for_coarsening_and_refinement(
        std::vector<const FlowVector *>{&current, &old});
    }



    template <int dim>
    void
    StokesProblem<dim>::finish_mesh_change()
    {
      std::vector<FlowVector>   values(2, owned_vector());
      std::vector<FlowVector *> targets{&values[0], &values[1]};
      transfer->interpolate(targets);
      transfer.reset();
      for (FlowVector &v : values)
        constraints.distribute(v);
      current = values[0];
      old     = values[1];
    }



    template <int dim>
    void
    StokesProblem<dim>::prepare_for_serialization()
    {
      transfer = std::make_unique<Transfer>(dofs);
      transfer->prepare_for_serialization(
        std::vector<const FlowVector *>{&current, &old});
    }



    template <int dim>
    void
    StokesProblem<dim>::release_transfer()
    {
      transfer.reset();
    }



    template <int dim>
    void
    StokesProblem<dim>::deserialize()
    {
      std::vector<FlowVector>   values(2, owned_vector());
      std::vector<FlowVector *> targets{&values[0], &values[1]};
      Transfer                  loaded(dofs);
      loaded.deserialize(targets);
      current = values[0];
      old     = values[1];
    }



    template class StokesProblem<2>;
    template class StokesProblem<3>;
  } // namespace Fluid
} // namespace Spheroid
