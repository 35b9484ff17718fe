// Set-up and the Newton iteration of the solid model; the assembly is in
// solid_assembly.cc, the statistics and fields in solid_output.cc.

#include <deal.II/base/utilities.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_solver.h>

#include <deal.II/lac/trilinos_sparsity_pattern.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/data_postprocessor.h>

#include <spheroid/core/dof_numbering.h>
#include <spheroid/core/model_registry.h>
#include <spheroid/io/cell_table.h>
#include <spheroid/solid/solid_model.h>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace Spheroid
{
  namespace Solid
  {
    using namespace dealii;

    template <int dim>
    void
    SolidModel<dim>::declare_parameters(ParameterHandler &prm)
    {
      SolidSolverParameters::declare_parameters(prm);
    }



    namespace
    {
      SolidSolverParameters
      parsed_solver_parameters(ParameterHandler &prm)
      {
        SolidSolverParameters parameters;
        parameters.parse_parameters(prm);
        return parameters;
      }
    } // namespace



    template <int dim>
    SolidModel<dim>::SolidModel(const SimulationContext<dim> &context,
                                ParameterHandler             &prm)
      : context(context)
      , parameters(parsed_solver_parameters(prm))
      , law(context.material)
      , fe(FE_Q<dim>(parameters.displacement_degree),
           dim,
           FE_Q<dim>(parameters.displacement_degree - 1),
           1)
      , dof_handler(context.triangulation)
      , mapping(parameters.displacement_degree)
      , quadrature(parameters.displacement_degree + 1)
      , face_quadrature(parameters.displacement_degree + 1)
      // The tangent is symmetric: over a step the law is hyperelastic in the
      // deformation (the history at the step's start fixed), and the
      // plates' penalties, frictionless or anchored, are springs.
      , direct_solver(parameters.direct_solver,
                      "Solid solver/Direct solver",
                      parameters.metis_ordering,
                      /* symmetric = */ true)
    {
      const double R = context.geometry.radius;
      // Forces are per unit depth in planar 2D.
      force_scale =
        context.material.instantaneous_shear_modulus() *
        std::pow(R, context.geometry.force_is_per_unit_depth() ? 1 : 2);
      pressure_residual_scale =
        context.material.instantaneous_shear_modulus() / R;

      AssertThrow(context.physics.surface_tension == 0,
                  ExcMessage("Physics/Surface tension: the solid model has no "
                             "surface tension; set it to 0 or use Model = "
                             "fluid."));
      AssertThrow(!context.physics.inertia,
                  ExcMessage("Physics/Inertia: the solid model is "
                             "quasi-static; set it to false or use Model = "
                             "fluid."));
      AssertThrow(context.geometry.shape().has_sample_mesh(),
                  ExcMessage(
                    "Geometry/Shape = " + context.geometry.shape_name() +
                    ": the solid model meshes spheres, cylinders "
                    "and cubes only; use Model = fluid."));
      AssertThrow(!context.physics.has_net_weight() ||
                    context.schedule.release != Loading::Release::instantaneous,
                  ExcMessage("Physics/Gravity: with Loading/Release = "
                             "instantaneous no plate is left to carry the "
                             "solid sample's weight; use slow or none, or "
                             "equal densities."));
    }



    template <int dim>
    void
    SolidModel<dim>::create_mesh(const bool refine)
    {
      context.geometry.create_sample_mesh(context.triangulation, refine);
    }



    template <int dim>
    void
    SolidModel<dim>::setup()
    {
      setup_system();
      assemble(false);
      initial_volume = measures.volume;
    }



    template <int dim>
    void
    SolidModel<dim>::setup_system()
    {
      const MPI_Comm comm = context.mpi_communicator;
      mapping.initialize(MappingQ<dim>(parameters.displacement_degree),
                         context.triangulation);
      dof_handler.distribute_dofs(fe);
      // Displacements before pressures on each rank: the component blocks
      // stay visible in the matrix.
      renumber_by_block_within_each_rank(dof_handler);
      locally_owned_dofs = dof_handler.locally_owned_dofs();
      DoFTools::extract_locally_relevant_dofs(dof_handler,
                                              locally_relevant_dofs);
      pressure_dofs = DoFTools::extract_dofs(
        dof_handler, fe.component_mask(FEValuesExtractors::Scalar(dim)));

      make_constraints();

      TrilinosWrappers::SparsityPattern sparsity(locally_owned_dofs,
                                                 locally_owned_dofs,
                                                 locally_relevant_dofs,
                                                 comm);
      DoFTools::make_sparsity_pattern(dof_handler,
                                      sparsity,
                                      constraints,
                                      false,
                                      Utilities::MPI::this_mpi_process(comm));
      sparsity.compress();
      system_matrix.reinit(sparsity);

      system_rhs.reinit(locally_owned_dofs, comm);
      newton_update.reinit(locally_owned_dofs, comm);
      solution_owned.reinit(locally_owned_dofs, comm);
      solution.reinit(locally_owned_dofs, locally_relevant_dofs, comm);
      old_solution.reinit(locally_owned_dofs, locally_relevant_dofs, comm);
      older_solution.reinit(locally_owned_dofs, locally_relevant_dofs, comm);

      setup_history();

      // Reference heights of the vertical displacement DoFs, for the height.
      std::map<types::global_dof_index, Point<dim>> support_points;
      DoFTools::map_dofs_to_support_points(
        mapping,
        dof_handler,
        support_points,
        fe.component_mask(FEValuesExtractors::Scalar(dim - 1)));
      vertical_dofs.clear();
      for (const auto &[dof, point] : support_points)
        if (locally_owned_dofs.is_element(dof))
          vertical_dofs.emplace_back(dof, point[dim - 1]);

      // Penalty stiffness from the cell size at the contact surface: the
      // shortest edge of the free-surface faces (the fluid's h is the edge
      // of its smallest cell, which lies at its surface).
      double h = std::numeric_limits<double>::max();
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const auto &face : cell->face_iterators())
            if (face->at_boundary() &&
                face->boundary_id() == Geometry::BoundaryId::free_surface)
              h = std::min(h, face->minimum_vertex_distance());
      h                 = Utilities::MPI::min(h, comm);
      penalty_cell_size = h;
      normal_penalty =
        context.contact.normal_penalty(context.material.youngs_modulus, h);

      plates = context.geometry.plates(0, true);
      law.set_time_step(context.run.time_step);

      const types::global_dof_index n_pressure_dofs =
        Utilities::MPI::sum(pressure_dofs.n_elements(), comm);
      context.pcout << "solid model: "
                    << context.triangulation.n_global_active_cells()
                    << " cells, " << dof_handler.n_dofs() << " DoFs ("
                    << dof_handler.n_dofs() - n_pressure_dofs << " + "
                    << n_pressure_dofs << "), Q"
                    << parameters.displacement_degree << "-Q"
                    << parameters.displacement_degree - 1 << ", plate penalty "
                    << normal_penalty << " Pa/m" << std::endl;
    }



    template <int dim>
    void
    SolidModel<dim>::make_constraints()
    {
      constraints.clear();
      constraints.reinit(locally_relevant_dofs);
      DoFTools::make_hanging_node_constraints(dof_handler, constraints);

      const auto constrain_component = [&](const types::global_dof_index dof) {
        if (constraints.can_store_line(dof) && !constraints.is_constrained(dof))
          constraints.add_line(dof);
      };

      // Symmetry plane x_d = 0 (and the axis r = 0): no normal displacement.
      for (unsigned int d = 0; d < dim; ++d)
        if (context.geometry.has_symmetry_plane(d))
          {
            const ComponentMask mask =
              fe.component_mask(FEValuesExtractors::Scalar(d));
            const auto dofs = DoFTools::extract_boundary_dofs(
              dof_handler, mask, {Geometry::BoundaryId::symmetry_plane(d)});
            for (const auto dof : dofs)
              constrain_component(dof);
          }
      if (!context.geometry.is_reduced())
        {
          // The whole sample floats between frictionless plates: remove the
          // rigid motions by constraints that the symmetric solution
          // satisfies anyway: no horizontal motion on the axis, no vertical
          // motion of the centre, no rotation about the axis.  A sample
          // with a net weight is not symmetric: it rests on a plate, whose
          // contact holds it vertically, and its centre is left free.
          const bool   hold_centre = !context.physics.has_net_weight();
          const double tolerance   = 1e-8 * context.geometry.radius;
          unsigned int n_rigid     = 0;
          for (unsigned int c = 0; c < dim; ++c)
            {
              std::map<types::global_dof_index, Point<dim>> points;
              DoFTools::map_dofs_to_support_points(
                mapping,
                dof_handler,
                points,
                fe.component_mask(FEValuesExtractors::Scalar(c)));
              for (const auto &[dof, x] : points)
                {
                  double horizontal_distance = 0;
                  for (unsigned int d = 0; d + 1 < dim; ++d)
                    horizontal_distance += x[d] * x[d];
                  const bool on_axis =
                    std::sqrt(horizontal_distance) < tolerance;
                  const bool at_centre =
                    on_axis && std::abs(x[dim - 1]) < tolerance;
                  const bool on_x_axis = (dim == 3) && x[0] > tolerance &&
                                         std::abs(x[1]) < tolerance &&
                                         std::abs(x[dim - 1]) < tolerance;
                  if ((c < dim - 1 && on_axis) ||
                      (c == dim - 1 && at_centre && hold_centre) ||
                      (c == 1 && on_x_axis))
                    {
                      constrain_component(dof);
                      ++n_rigid;
                    }
                }
            }
          AssertThrow(
            Utilities::MPI::sum(n_rigid, context.mpi_communicator) > 0,
            ExcMessage("Geometry/Symmetry = " +
                       std::string(context.geometry.is_axisymmetric() ?
                                     "axisymmetric" :
                                     "full") +
                       ": the mesh has no "
                       "node at the sample centre to hold it in "
                       "place; increase Global refinement or use "
                       "Symmetry = octant."));
        }
      constraints.close();
    }



    template <int dim>
    void
    SolidModel<dim>::setup_history()
    {
      const unsigned int n_q = quadrature.size();
      const unsigned int n_surface =
        GeometryInfo<dim>::faces_per_cell * face_quadrature.size();
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            history.initialize(cell, n_q);
            for (const auto &point : history.get_data(cell))
              point->state = law.initial_state();
            if (cell->at_boundary())
              surface_history.initialize(cell, n_surface);
          }
    }



    template <int dim>
    void
    SolidModel<dim>::set_solution(const Vector &owned)
    {
      solution_owned = owned;
      constraints.distribute(solution_owned);
      solution = solution_owned;
    }



    template <int dim>
    double
    SolidModel<dim>::residual_norm() const
    {
      double displacement_part = 0, pressure_part = 0;
      for (const auto dof : locally_owned_dofs)
        {
          const double r = system_rhs[dof];
          if (pressure_dofs.is_element(dof))
            pressure_part += r * r;
          else
            displacement_part += r * r;
        }
      const MPI_Comm comm = context.mpi_communicator;
      displacement_part   = Utilities::MPI::sum(displacement_part, comm);
      pressure_part       = Utilities::MPI::sum(pressure_part, comm);
      // The pressure rows are volumes; G0/R turns them into forces.
      return std::sqrt(displacement_part + pressure_residual_scale *
                                             pressure_residual_scale *
                                             pressure_part);
    }



    template <int dim>
    double
    SolidModel<dim>::displacement_update_size() const
    {
      double largest = 0;
      for (const auto dof : locally_owned_dofs)
        if (!pressure_dofs.is_element(dof))
          largest = std::max(largest, std::abs(newton_update[dof]));
      return Utilities::MPI::max(largest, context.mpi_communicator);
    }



    template <int dim>
    void
    SolidModel<dim>::solve_linear_system(const bool refactorise)
    {
      TimerOutput::Scope scope(context.timer, "linear solve");
      direct_solver.solve(system_matrix,
                          newton_update,
                          system_rhs,
                          refactorise);
      constraints.distribute(newton_update);
      ++linear_iterations;
    }



    template <int dim>
    StepStatus
    SolidModel<dim>::solve_time_step(const double t_old, const double t_new)
    {
      step_length = t_new - t_old;
      law.set_time_step(step_length);
      const Loading::LoadingSchedule &schedule = context.schedule;
      plates = context.geometry.plates(schedule.plate_approach(t_new),
                                       schedule.plates_present(t_new));
      step_approach_rate = schedule.approach_rate(t_new);

      // Predictor: extrapolate the last step's motion while the plates keep
      // their speed; otherwise start from the last state.
      Vector start(locally_owned_dofs, context.mpi_communicator);
      start = old_solution;
      if (previous_step_length > 0 && plates.present &&
          step_approach_rate == previous_approach_rate)
        {
          Vector older(locally_owned_dofs, context.mpi_communicator);
          older = older_solution;
          start.sadd(1 + step_length / previous_step_length,
                     -step_length / previous_step_length,
                     older);
        }
      set_solution(start);

      StepStatus status;
      linear_iterations = 0;
      std::ostringstream history_line;
      history_line << std::scientific << std::setprecision(1);

      // The tangent's factors are used again while the last update, taken
      // whole, reduced the residual tenfold and the plates touch the
      // tangent's surface points: near the solution the tangent changes
      // little, within a step and from one step to the next, and a
      // back-substitution costs a small part of an assembly and a
      // factorisation.  An update from kept factors that does not reduce
      // the residual tenfold is discarded and the iteration repeated with a
      // fresh tangent.  A step starts from the factors the last accepted
      // step ended with, unless a checkpoint was written since, so that a
      // resumed run repeats the uninterrupted one.
      bool reuse_factors = factors_carry_over;
      if (reuse_factors)
        {
          assemble(false);
          reuse_factors = (measures.contact_area == tangent_contact_area);
        }
      if (!reuse_factors)
        assemble(true);
      double       residual = measures.valid ? residual_norm() : HUGE_VAL;
      const double initial_residual = residual;
      double       last_update_size = HUGE_VAL;
      const double tolerance =
        std::max(parameters.relative_tolerance * initial_residual,
                 parameters.absolute_tolerance * force_scale);
      history_line << (context.geometry.force_is_per_unit_depth() ?
                         "|R|/(G0 R) = " :
                         "|R|/(G0 R^2) = ")
                   << residual / force_scale << ", then relative:";

      // Converged: the residual is small, or it has reached its round-off
      // floor (which grows with the penalty stiffness) while the updates
      // have become negligible against the sample size.
      const auto newton_converged = [&](const double residual_now) {
        return residual_now <= tolerance ||
               (last_update_size < 1e-11 * context.geometry.radius &&
                residual_now < 1e-5 * initial_residual);
      };

      // The limit counts the iterations with a fresh tangent: one on kept
      // factors has reduced the residual tenfold at each iteration before
      // it, so their runs are short.
      unsigned int fresh_iterations = 0;
      for (;;)
        {
          if (!std::isfinite(residual))
            {
              status.summary = "non-finite residual or inverted element";
              return status;
            }
          if (newton_converged(residual))
            break;
          if (!reuse_factors &&
              fresh_iterations++ == parameters.max_newton_iterations)
            {
              status.summary =
                "no convergence in " +
                std::to_string(parameters.max_newton_iterations) +
                " iterations";
              return status;
            }

          solve_linear_system(!reuse_factors);
          ++status.n_nonlinear_iterations;

          // Backtracking line search on the residual norm.  Trials assemble
          // the residual only; the tangent follows once a trial is accepted
          // and the iteration has not converged yet (from a good predictor
          // most steps converge at the first trial).
          Vector base(solution_owned);
          double step = 1, trial_residual = HUGE_VAL;
          for (unsigned int ls = 0;; ++ls)
            {
              Vector trial(base);
              trial.add(step, newton_update);
              set_solution(trial);
              assemble(false);
              trial_residual = measures.valid ? residual_norm() : HUGE_VAL;
              if (trial_residual < (1 - 1e-4 * step) * residual ||
                  ls == parameters.max_line_search_steps || reuse_factors)
                break;
              step *= 0.5;
            }
          if (reuse_factors && !(trial_residual < 0.1 * residual))
            {
              set_solution(base);
              assemble(true);
              reuse_factors = false;
              history_line << " (fresh tangent)";
              continue;
            }
          reuse_factors = step == 1 && trial_residual < 0.1 * residual &&
                          measures.contact_area == tangent_contact_area;
          residual         = trial_residual;
          last_update_size = step * displacement_update_size();
          history_line << " " << residual / initial_residual;
          if (step < 1)
            history_line << "(ls " << step << ")";
          if (std::isfinite(residual) && !newton_converged(residual) &&
              !reuse_factors)
            assemble(true);
        }

      status.converged           = true;
      status.n_linear_iterations = linear_iterations;
      status.summary             = history_line.str();
      return status;
    }



    template <int dim>
    void
    SolidModel<dim>::accept_time_step()
    {
      if (!sensitivity_entries.empty())
        compute_sensitivities();
      factors_carry_over = true;
      update_history();
      old_solution_derivatives = solution_derivatives;
      older_solution           = old_solution;
      old_solution             = solution;
      previous_step_length     = step_length;
      previous_approach_rate   = step_approach_rate;
    }



    template <int dim>
    void
    SolidModel<dim>::reject_time_step()
    {
      Vector old(locally_owned_dofs, context.mpi_communicator);
      old = old_solution;
      set_solution(old);
      factors_carry_over = false;
    }



    template class SolidModel<2>;
    template class SolidModel<3>;

    namespace
    {
      const ModelRegistration<SolidModel>
        registration("solid",
                     "finite-strain viscoelastic solid, Lagrangian",
                     {"Young's modulus",
                      "Poisson's ratio",
                      "Alpha",
                      "Relaxation time",
                      "Prony series"});
    }
  } // namespace Solid
} // namespace Spheroid
