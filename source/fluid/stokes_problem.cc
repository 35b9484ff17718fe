// The fluid's Stokes problem of one step: the assembly from the terms, the
// plates' contact iteration and the linear solves.  The DoFs, the block
// layout and the transfers are in stokes_problem_setup.cc.
//
// The problem: with test function w (D(w) its symmetric gradient),
//   bulk terms (ViscoelasticStokesTerm, InertiaTerm, SampleWeightTerm,
//   AmbientPlateForcing) + surface terms on the zero level set Gamma
//   (SurfaceTension, SurfaceContact) = 0,  continuity -int q div v = 0.
// The force on the upper plate is the reaction of both plate terms.  In an
// axisymmetric scene every integral carries 2 pi r.  See doc/fluid-model.md.

#include <deal.II/base/utilities.h>
#include <deal.II/hp/q_collection.h>
#include <deal.II/non_matching/fe_immersed_values.h>
#include <deal.II/non_matching/quadrature_generator.h>

#include <spheroid/fluid/field_tools.h>
#include <spheroid/fluid/level_set.h>
#include <spheroid/fluid/stokes_problem.h>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace Spheroid
{
  namespace Fluid
  {
    using namespace dealii;

    namespace
    {
      /// The smallest part of a cut cell (of the reference cell's measure),
      /// on either side, for a pressure jump in that cell.
      constexpr double minimal_jump_fraction = 1e-2;
    } // namespace

    template <int dim>
    void
    StokesProblem<dim>::assemble_bulk(const FlowStep<dim>          &step,
                                      const TransportedFields<dim> &transported)
    {
      TimerOutput::Scope                 scope(context.timer, "flow assembly");
      std::vector<const FlowTerm<dim> *> terms;
      for (const auto &term : bulk_terms)
        terms.push_back(term.get());
      if (!step.plates.plates.empty())
        terms.push_back(&ambient_forcing);
      const bool with_surface_tension = (context.physics.surface_tension != 0);

      FlowScratch<dim> scratch(mapping,
                               fe,
                               scalar_space.fe(),
                               quadrature,
                               context.geometry,
                               context.physics.inertia);
      FlowCellSystem   cell_system(fe.n_dofs_per_cell());
      // The cut cells' quadratures on the two sides of the zero level set
      // of the transported phi and on it (the generator keeps references:
      // the collection must outlive it).
      const hp::QCollection<1>                      part_rule(QGauss<1>(3));
      NonMatching::DiscreteQuadratureGenerator<dim> cut_generator(
        part_rule, scalar_space.dof_handler(), transported.level_set);
      const bool cut_cells = parameters.cut_cell_integration;

      const auto add_terms = [&]() {
        for (unsigned int q = 0; q < scratch.n_points(); ++q)
          {
            scratch.select_point(q, step.smoothing_width);
            for (const FlowTerm<dim> *term : terms)
              term->add(scratch, step, cell_system);
          }
      };

      bulk_matrix = 0;
      bulk_rhs    = 0;
      for (const auto &cell : dofs.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const auto scalar_cell =
              same_cell<dim>(cell, scalar_space.dof_handler());
            const bool inside =
              LevelSet<dim>::inside(scalar_cell, transported.level_set);
            const bool cut =
              !inside &&
              vertex_range<dim>(scalar_cell, transported.level_set).first < 0;
            if (cut && (cut_cells || with_surface_tension))
              cut_generator.generate(cell);
            cell_system.clear();
            bool jump_active = false;
            if (cut && cut_cells)
              {
                // Each side over its own part: the sample's stress stops at
                // the surface instead of fading across a band of cells, and
                // the ambient side has a pressure of its own (the P1disc
                // pressure plus the jump), so that the surface's normal
                // stress can jump.  Where one side is a sliver, the two
                // pressures would be nearly indistinguishable on it: there
                // the sides share one.
                const Quadrature<dim> &outside =
                  cut_generator.get_outside_quadrature();
                double outside_fraction = 0;
                for (const double w : outside.get_weights())
                  outside_fraction += w;
                jump_active =
                  has_pressure_jump() &&
                  std::min(outside_fraction, 1 - outside_fraction) >=
                    minimal_jump_fraction;
                // (A part is empty where the surface only touches a
                // vertex.)
                for (const auto &[part, indicator] :
                     {std::make_pair(&cut_generator.get_inside_quadrature(),
                                     1.),
                      std::make_pair(&outside, 0.)})
                  if (part->size() > 0)
                    {
                      scratch.reinit(cell,
                                     scalar_cell,
                                     transported,
                                     old,
                                     *part,
                                     indicator,
                                     jump_active);
                      add_terms();
                    }
              }
            else if (cut_cells)
              {
                scratch.reinit(
                  cell, scalar_cell, transported, old, inside ? 1. : 0.);
                add_terms();
              }
            else
              {
                scratch.reinit(cell, scalar_cell, transported, old);
                add_terms();
              }
            if (has_pressure_jump() && !jump_active)
              scratch.pin_pressure_jump(cell_system,
                                        cell->measure() /
                                          parameters.ambient_viscosity);
            if (with_surface_tension && cut)
              {
                // (No timer section here: its start is collective, and
                // only the ranks with cut cells get here.)
                const NonMatching::ImmersedSurfaceQuadrature<dim> &surface =
                  cut_generator.get_surface_quadrature();
                if (surface.size() > 0)
                  {
                    NonMatching::FEImmersedSurfaceValues<dim> values(
                      mapping,
                      fe,
                      surface,
                      update_values | update_gradients |
                        update_quadrature_points | update_normal_vectors |
                        update_JxW_values);
                    values.reinit(
                      typename DoFHandler<dim>::cell_iterator(cell));
                    surface_tension.add(values,
                                        context.geometry,
                                        step,
                                        cell_system);
                  }
              }
            cell->get_dof_indices(cell_system.dof_indices);
            constraints.distribute_local_to_global(cell_system.matrix,
                                                   cell_system.rhs,
                                                   cell_system.dof_indices,
                                                   bulk_matrix,
                                                   bulk_rhs);
          }
      bulk_matrix.compress(VectorOperation::add);
      bulk_rhs.compress(VectorOperation::add);
    }



    template <int dim>
    void
    StokesProblem<dim>::assemble_contact_iterate(
      const FlowStep<dim>          &step,
      const TransportedFields<dim> &transported,
      const bool                    first_iterate)
    {
      TimerOutput::Scope scope(context.timer, "flow contact assembly");
      matrix.copy_from(bulk_matrix);
      rhs = bulk_rhs;
      // The copy leaves the vector in insert mode, and the first addition
      // would then finish the insertion, a collective step, on the ranks
      // with cut cells alone: finish it here on all.
      rhs.compress(VectorOperation::insert);
      // (The ambient parts follow from the final iterate.)
      last_measures = FlowMeasures();
      contact_set.begin_iterate(first_iterate);
      if (step.plates.plates.empty())
        return;

      FlowCellSystem                   cell_system(fe.n_dofs_per_cell());
      SurfaceContactTally              tally;
      std::vector<Tensor<1, dim>>      velocity;
      const FEValuesExtractors::Vector velocity_part(0);
      const hp::QCollection<1>         surface_rule(QGauss<1>(3));
      NonMatching::DiscreteQuadratureGenerator<dim> surface_generator(
        surface_rule, scalar_space.dof_handler(), transported.level_set);
      for (const auto &cell : dofs.active_cell_iterators())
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
            NonMatching::FEImmersedSurfaceValues<dim> values(
              mapping,
              fe,
              surface,
              update_values | update_quadrature_points | update_JxW_values);
            // The DoFHandler form of reinit, for the function values.
            values.reinit(typename DoFHandler<dim>::cell_iterator(cell));
            velocity.resize(surface.size());
            values[velocity_part].get_function_values(current, velocity);
            cell_system.clear();
            surface_contact.add(values,
                                velocity,
                                context.geometry,
                                step,
                                contact_set,
                                tally,
                                cell_system);
            cell->get_dof_indices(cell_system.dof_indices);
            constraints.distribute_local_to_global(cell_system.matrix,
                                                   cell_system.rhs,
                                                   cell_system.dof_indices,
                                                   matrix,
                                                   rhs);
          }
      matrix.compress(VectorOperation::add);
      rhs.compress(VectorOperation::add);

      const MPI_Comm comm   = context.mpi_communicator;
      last_measures.surface = tally.forces.summed(comm);
      last_measures.active_points =
        Utilities::MPI::sum(tally.active_points, comm);
      last_measures.switched_points =
        Utilities::MPI::sum(contact_set.n_switched(), comm);
    }



    template <int dim>
    void
    StokesProblem<dim>::measure_ambient_forces(
      const FlowStep<dim>          &step,
      const TransportedFields<dim> &transported)
    {
      last_measures.ambient = Contact::PlateForces();
      if (step.plates.plates.empty())
        return;
      const FEValuesExtractors::Vector velocity(0);
      FEValues<dim>                    flow_values(mapping,
                                fe,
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
      for (const auto &cell : dofs.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            flow_values.reinit(cell);
            scalar_values.reinit(
              same_cell<dim>(cell, scalar_space.dof_handler()));
            scalar_values.get_function_values(transported.level_set, level_set);
            flow_values[velocity].get_function_values(current, v);
            for (unsigned int q = 0; q < n_q; ++q)
              {
                const Point<dim> &x = flow_values.quadrature_point(q);
                const std::vector<Tensor<2, dim>> forcing =
                  ambient_forcing.forcing(x, level_set[q], step);
                const double JxW =
                  flow_values.JxW(q) * context.geometry.measure_weight(x);
                for (unsigned int k = 0; k < forcing.size(); ++k)
                  {
                    const Contact::RigidPlate &plate = step.plates.plates[k];
                    Tensor<1, dim>             n;
                    n[dim - 1] = plate.side;
                    const Tensor<1, dim> v_plate =
                      AmbientPlateForcing<dim>::plate_velocity(step, k);
                    last_measures.ambient.add(plate,
                                              step.plates,
                                              (forcing[k] * (v[q] - v_plate)) *
                                                n * JxW);
                  }
              }
          }
      last_measures.ambient =
        last_measures.ambient.summed(context.mpi_communicator);
    }



    template <int dim>
    bool
    StokesProblem<dim>::solve_linear(const bool loose, FlowSolveReport &report)
    {
      TimerOutput::Scope scope(context.timer, "flow solve");
      if (parameters.iterative_stokes)
        {
          // The last iterate (or step) is the initial guess.
          owned_solution = current;
          const StokesSolver::Report solve =
            iterative_solver.solve(matrix, owned_solution, rhs, loose);
          report.krylov_iterations += solve.iterations;
          if (!solve.converged)
            {
              std::ostringstream message;
              message << "the iterative Stokes solver reached only "
                      << std::setprecision(3) << solve.relative_residual
                      << " in " << solve.iterations
                      << " iterations (Fluid solver/Maximum Stokes solver "
                         "iterations)";
              report.failure = message.str();
              return false;
            }
        }
      else
        direct_solver.solve(matrix.block(0, 0),
                            owned_solution.block(0),
                            rhs.block(0));
      constraints.distribute(owned_solution);
      current = owned_solution;
      return true;
    }



    template <int dim>
    FlowSolveReport
    StokesProblem<dim>::solve(const FlowStep<dim>          &step,
                              const TransportedFields<dim> &transported)
    {
      // The contact iterates differ only in the contact on the surface.
      // The iterative solver solves an iterate that follows a change of the
      // pushed points loosely (it only decides which points are pushed),
      // and solves again to the tolerance once the set stays.  The step's
      // first solve is to the tolerance where the last step's first set
      // held (then it is likely the step's only solve), and loose after a
      // step whose set changed (where a compression's contact zone grows,
      // nearly every step).
      FlowSolveReport report;
      assemble_bulk(step, transported);
      const bool first_solve_loose = !set_held;
      set_held                     = false;
      bool set_changed             = false;
      bool last_solve_loose        = false;
      for (report.contact_iterations = 1;; ++report.contact_iterations)
        {
          assemble_contact_iterate(step,
                                   transported,
                                   report.contact_iterations == 1);
          const unsigned int switched = last_measures.switched_points;
          const bool settled = report.contact_iterations > 1 && switched == 0;
          set_changed        = set_changed || switched > 0;
          if (settled && !last_solve_loose)
            break;
          last_solve_loose =
            parameters.iterative_stokes && !settled &&
            (report.contact_iterations > 1 || first_solve_loose);
          if (!solve_linear(last_solve_loose, report))
            return report;
          ++report.n_solves;
          if (!std::isfinite(owned_solution.l2_norm()))
            {
              report.failure = "non-finite velocity";
              return report;
            }
          if (report.contact_iterations == parameters.max_contact_iterations)
            {
              report.failure = "the plates' active set did not settle in " +
                               std::to_string(report.contact_iterations) +
                               " Stokes solves";
              return report;
            }
        }
      set_held = !set_changed;
      contact_set.remember();
      measure_ambient_forces(step, transported);
      report.converged = true;
      return report;
    }



    template <int dim>
    void
    StokesProblem<dim>::accept()
    {
      old = current;
    }



    template <int dim>
    void
    StokesProblem<dim>::reject()
    {
      current = old;
    }



    template class StokesProblem<2>;
    template class StokesProblem<3>;
  } // namespace Fluid
} // namespace Spheroid
