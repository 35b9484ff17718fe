// Set-up, the time step and the output of the fluid model; the Stokes
// assembly is in fluid_flow.cc, transport and local updates in
// fluid_transport.cc.

#include <deal.II/base/function.h>
#include <deal.II/base/utilities.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_dgp.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/vector_tools.h>

#include <spheroid/core/dof_numbering.h>
#include <spheroid/core/model_registry.h>
#include <spheroid/fluid/fluid_model.h>
#include <spheroid/io/cell_table.h>

#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>

namespace Spheroid
{
  namespace Fluid
  {
    using namespace dealii;

    void
    FluidSolverParameters::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Fluid solver");
      prm.declare_entry("Ambient viscosity",
                        "1e-2",
                        Patterns::Double(0),
                        "Viscosity of the Newtonian medium around the sample "
                        "[Pa s]: a numerical choice (the real PBS has 1e-3); "
                        "results must not depend on it (doc/fluid-model.md).");
      prm.declare_entry("Ambient plate penalty",
                        "1000",
                        Patterns::Double(0),
                        "Keeps the ambient medium from flowing through the "
                        "plates: in each plate's region a forcing of this "
                        "factor times the Ambient viscosity over the squared "
                        "cell size [Pa s / m^2] drives the medium to the "
                        "plate's velocity (the sample meets the plates on its "
                        "surface, with the Contact entries).");
      prm.declare_entry("Interface thickness",
                        "1",
                        Patterns::Double(0.5, 10),
                        "Half-width of the smoothed sample and plate "
                        "indicators, in cells.");
      prm.declare_entry("Maximum contact iterations",
                        "20",
                        Patterns::Integer(1, 100),
                        "Stokes solves per step to settle which sample points "
                        "the plates push; more counts as a failed step.");
      prm.declare_entry("Maximum interface Courant number",
                        "1",
                        Patterns::Double(0),
                        "Largest distance, in cells, that the sample's surface "
                        "may move in one step; a longer step is cut (the "
                        "transport and the plate contact see the surface "
                        "only where it was at the start of the step).");
      prm.declare_entry("Transport scheme",
                        "Crank-Nicolson",
                        Patterns::Selection("implicit Euler|Crank-Nicolson"),
                        "Time scheme of the transport of the level set and "
                        "the tensors (both with SUPG): Crank-Nicolson (second "
                        "order) or implicit Euler (first order; it damps a "
                        "surface that turns).");
      prm.declare_entry("Reinitialise level set",
                        "true",
                        Patterns::Bool(),
                        "After every step, reset phi to the signed distance "
                        "from its zero level set at the vertices of the "
                        "cells that level set does not cut (the cut cells "
                        "keep theirs, so the surface does not move).");
      prm.declare_entry("Extend tensors",
                        "true",
                        Patterns::Bool(),
                        "After every step, give the nodes outside the sample "
                        "the elastic tensors of the nearest sample node on its "
                        "surface, so that the transport does not smear a jump "
                        "to the tensors at rest into the sample; false keeps "
                        "them at rest outside.");
      prm.declare_entry("Interface refinement",
                        "0",
                        Patterns::Integer(0, 6),
                        "Extra levels of refinement of the cells near the "
                        "sample's surface (see Interface refinement width), "
                        "coarsened again once the surface has left them; 0 "
                        "keeps the uniform mesh of Geometry/Global "
                        "refinement.");
      prm.declare_entry("Interface refinement width",
                        "3",
                        Patterns::Double(0.5, 20),
                        "With Interface refinement: a cell is refined while "
                        "the sample's surface is within this many of the "
                        "cell's own sizes of it, and coarsened once the "
                        "surface is further than 2 width + 2 of them away "
                        "(the gap keeps a cell from flipping step by step). "
                        "The surface moves less than a cell a step, so 1 "
                        "keeps it inside the finest cells, with about a third "
                        "fewer cells than 3; 3 refines most of the inside of "
                        "a sample on a coarse global mesh as well.");
      prm.declare_entry("Pressure element",
                        "discontinuous linear",
                        Patterns::Selection(
                          "discontinuous linear|continuous linear"),
                        "Pressure of the Q2 velocity: discontinuous linear "
                        "(Q2-P1disc: the pressure may jump between cells, "
                        "the mass balance holds cell by cell) or continuous "
                        "linear (Taylor-Hood Q2-Q1, which smears the "
                        "pressure's jump at the sample's surface over the "
                        "cells around it).");
      prm.declare_entry("Direct solver",
                        "Amesos_Mumps",
                        Patterns::Selection("Amesos_Mumps|Amesos_Klu"),
                        "Parallel sparse direct solver (Trilinos Amesos) for "
                        "the transport systems, and for the Stokes system "
                        "when Stokes solver = direct.");
      DirectSolver::declare_ordering_parameter(prm);
      prm.declare_entry("Stokes solver",
                        "direct",
                        Patterns::Selection("direct|iterative"),
                        "direct: factorise the Stokes system (Direct solver); "
                        "iterative: FGMRES with a block preconditioner "
                        "(multigrid on the velocity, scaled BFBt for the "
                        "pressure; needs Pressure element = discontinuous "
                        "linear), for 3D meshes the direct solver cannot "
                        "afford (doc/fluid-model.md).");
      prm.declare_entry("Stokes solver tolerance",
                        "1e-8",
                        Patterns::Double(1e-14, 1e-2),
                        "Iterative Stokes solver: reduction of the residual "
                        "of the scaled system, relative to its right-hand "
                        "side (its square root for the contact iterates "
                        "that follow a change of the pushed points).");
      prm.declare_entry("Maximum Stokes solver iterations",
                        "300",
                        Patterns::Integer(10, 10000),
                        "Iterative Stokes solver: FGMRES iterations before "
                        "the step counts as failed (and is cut).");
      prm.leave_subsection();
    }



    void
    FluidSolverParameters::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Fluid solver");
      ambient_viscosity      = prm.get_double("Ambient viscosity");
      ambient_plate_penalty  = prm.get_double("Ambient plate penalty");
      interface_thickness    = prm.get_double("Interface thickness");
      max_contact_iterations = prm.get_integer("Maximum contact iterations");
      max_interface_courant =
        prm.get_double("Maximum interface Courant number");
      direct_solver    = prm.get("Direct solver");
      metis_ordering   = (prm.get("Direct solver ordering") == "metis");
      iterative_stokes = (prm.get("Stokes solver") == "iterative");
      stokes_tolerance = prm.get_double("Stokes solver tolerance");
      max_stokes_iterations =
        prm.get_integer("Maximum Stokes solver iterations");
      reinitialise_level_set     = prm.get_bool("Reinitialise level set");
      interface_refinement       = prm.get_integer("Interface refinement");
      interface_refinement_width = prm.get_double("Interface refinement width");
      extend_tensors             = prm.get_bool("Extend tensors");
      discontinuous_pressure =
        (prm.get("Pressure element") == "discontinuous linear");
      transport_theta =
        (prm.get("Transport scheme") == "Crank-Nicolson" ? 0.5 : 1.);
      prm.leave_subsection();
    }



    template <int dim>
    void
    FluidModel<dim>::declare_parameters(ParameterHandler &prm)
    {
      FluidSolverParameters::declare_parameters(prm);
    }



    namespace
    {
      FluidSolverParameters
      parsed_parameters(ParameterHandler &prm)
      {
        FluidSolverParameters parameters;
        parameters.parse_parameters(prm);
        return parameters;
      }

      /// The pressure's finite element of Fluid solver/Pressure element.
      template <int dim>
      std::unique_ptr<FiniteElement<dim>>
      pressure_element(const bool discontinuous)
      {
        if (discontinuous)
          return std::make_unique<FE_DGP<dim>>(1);
        return std::make_unique<FE_Q<dim>>(1);
      }
    } // namespace



    template <int dim>
    FluidModel<dim>::FluidModel(const SimulationContext<dim> &context,
                                ParameterHandler             &prm)
      : context(context)
      , parameters(parsed_parameters(prm))
      , law(context.material)
      , flow_fe(FE_Q<dim>(2),
                dim,
                *pressure_element<dim>(parameters.discontinuous_pressure),
                1)
      , flow_dof_handler(context.triangulation)
      , scalar_space(context.triangulation,
                     mapping,
                     parameters.direct_solver,
                     parameters.metis_ordering,
                     parameters.transport_theta)
      , interface(scalar_space, mapping, context.geometry, context.timer)
      , quadrature(3)
      , flow_solver(parameters.direct_solver,
                    "Fluid solver/Direct solver",
                    parameters.metis_ordering)
      , iterative_flow_solver(parameters.stokes_tolerance,
                              parameters.max_stokes_iterations)
    {
      AssertThrow(context.material.beta < 1,
                  ExcMessage("Material/Beta must be below 1 for the fluid "
                             "model."));
      AssertThrow(!parameters.iterative_stokes ||
                    parameters.discontinuous_pressure,
                  ExcMessage("Fluid solver/Stokes solver = iterative needs "
                             "Fluid solver/Pressure element = discontinuous "
                             "linear."));
      // With creeping flow and only open (traction-free) box faces left, the
      // whole box's content could move; inertia gives the flow a frame.
      AssertThrow(!context.physics.has_net_weight() ||
                    context.schedule.release !=
                      Loading::Release::instantaneous ||
                    context.physics.inertia,
                  ExcMessage("Physics/Gravity: with Loading/Release = "
                             "instantaneous and creeping flow nothing "
                             "holds the box's content once the plates are "
                             "gone (its faces are open); set "
                             "Physics/Inertia = true, use slow or none, or "
                             "equal densities."));
    }



    template <int dim>
    void
    FluidModel<dim>::create_mesh(const bool refine)
    {
      context.geometry.create_box_mesh(context.triangulation, refine);
    }



    template <int dim>
    void
    FluidModel<dim>::setup()
    {
      base_level = context.triangulation.n_global_levels() - 1;
      setup_flow();
      setup_scalars();
      setup_mesh_data();
      law.set_time_step(context.run.time_step);
      initialise_fields();
      refine_initial_mesh();
      // The zero level set of the interpolated signed distance lies inside
      // a convex sample's surface (by a fraction of a cell, which the force
      // multiplies); a constant shift gives the sample its volume.
      plates = context.geometry.plates(0, true);
      interface.set_target_volume(context.geometry.sample_volume() /
                                  context.geometry.volume_factor());
      interface.restore_volume(fields.level_set, plates);

      const types::global_dof_index n_flow = flow_dof_handler.n_dofs();
      const types::global_dof_index n_scalar =
        scalar_space.dof_handler().n_dofs();
      context.pcout << "fluid model: "
                    << context.triangulation.n_global_active_cells()
                    << " cells, " << n_flow << " flow DoFs ("
                    << (parameters.discontinuous_pressure ? "Q2-P1disc" :
                                                            "Q2-Q1")
                    << "), " << n_scalar
                    << " DoFs per scalar field (Q1: level set and "
                    << 2 * (n_tensor_components +
                            (context.geometry.is_axisymmetric() ? 1 : 0))
                    << " tensor components)" << std::endl;
    }



    template <int dim>
    void
    FluidModel<dim>::setup_mesh_data()
    {
      double h = std::numeric_limits<double>::max();
      for (const auto &cell : context.triangulation.active_cell_iterators())
        if (cell->is_locally_owned())
          h = std::min(h, cell->diameter() / std::sqrt(1. * dim));
      minimal_cell_size = Utilities::MPI::min(h, context.mpi_communicator);
      interface.set_cell_size(minimal_cell_size);
    }



    template <int dim>
    void
    FluidModel<dim>::setup_flow()
    {
      // The solver first: its factors refer to the old matrix and vectors.
      flow_solver.reset();
      const MPI_Comm comm = context.mpi_communicator;
      flow_dof_handler.distribute_dofs(flow_fe);
      if (parameters.iterative_stokes)
        {
          // Velocity first, then pressure: the iterative solver works on
          // the two blocks.
          std::vector<unsigned int> block_of_component(dim + 1, 0);
          block_of_component[dim] = 1;
          renumber_by_block_within_each_rank(flow_dof_handler,
                                             block_of_component);
          const IndexSet owned = flow_dof_handler.locally_owned_dofs();
          ComponentMask  velocity(dim + 1, true);
          velocity.set(dim, false);
          const types::global_dof_index n_owned_velocity =
            DoFTools::extract_dofs(flow_dof_handler, velocity).n_elements();
          const BlockNumbering           blocks(owned,
                                      {n_owned_velocity,
                                                 owned.n_elements() - n_owned_velocity},
                                      comm);
          std::vector<std::vector<bool>> constant_modes;
          DoFTools::extract_constant_modes(flow_dof_handler,
                                           velocity,
                                           constant_modes);
          iterative_flow_solver.reinit(blocks, constant_modes, comm);
        }
      flow_owned = flow_dof_handler.locally_owned_dofs();
      DoFTools::extract_locally_relevant_dofs(flow_dof_handler, flow_relevant);

      // Symmetry planes: no flow through them; the other faces are open
      // (traction free).
      flow_constraints.clear();
      flow_constraints.reinit(flow_relevant);
      DoFTools::make_hanging_node_constraints(flow_dof_handler,
                                              flow_constraints);
      for (unsigned int d = 0; d < dim; ++d)
        if (context.geometry.has_symmetry_plane(d))
          {
            ComponentMask mask(dim + 1, false);
            mask.set(d, true);
            VectorTools::interpolate_boundary_values(
              mapping,
              flow_dof_handler,
              Geometry::BoundaryId::symmetry_plane(d),
              Functions::ZeroFunction<dim>(dim + 1),
              flow_constraints,
              mask);
          }
      flow_constraints.close();

      TrilinosWrappers::SparsityPattern sparsity(flow_owned,
                                                 flow_owned,
                                                 flow_relevant,
                                                 comm);
      DoFTools::make_sparsity_pattern(flow_dof_handler,
                                      sparsity,
                                      flow_constraints,
                                      false,
                                      Utilities::MPI::this_mpi_process(comm));
      sparsity.compress();
      flow_matrix.reinit(sparsity);
      flow_bulk_matrix.reinit(sparsity);
      flow_rhs.reinit(flow_owned, comm);
      flow_bulk_rhs.reinit(flow_owned, comm);
      flow_owned_solution.reinit(flow_owned, comm);
      flow_solution.reinit(flow_owned, flow_relevant, comm);
      old_flow_solution.reinit(flow_owned, flow_relevant, comm);
    }



    template <int dim>
    void
    FluidModel<dim>::setup_scalars()
    {
      scalar_space.setup();
      for (ScalarFields *f : {&fields, &new_fields, &transported})
        f->reinit(scalar_space);
    }



    template <int dim>
    void
    FluidModel<dim>::initialise_fields()
    {
      // The sample's faces often lie on mesh faces; a shift of 1e-3 cells
      // keeps phi off zero at the vertices, so that the surface always cuts
      // cells (where the contact quadrature lives).
      const Geometry::SampleGeometry<dim> &geometry = context.geometry;
      const double                         offset   = 1e-3 * minimal_cell_size;
      const ScalarFunctionFromFunctionObject<dim> distance(
        [&geometry, offset](const Point<dim> &x) {
          return geometry.signed_distance(x) + offset;
        });
      Vector owned(scalar_space.owned(), context.mpi_communicator);
      VectorTools::interpolate(mapping,
                               scalar_space.dof_handler(),
                               distance,
                               owned);
      scalar_space.constraints().distribute(owned);
      fields.level_set = owned;

      fields.set_tensors_at_rest(scalar_space);
      flow_solution     = 0;
      old_flow_solution = 0;
    }



    template <int dim>
    StepStatus
    FluidModel<dim>::solve_time_step(const double t_old, const double t_new)
    {
      step_length = t_new - t_old;
      law.set_time_step(step_length);
      const Loading::LoadingSchedule &schedule = context.schedule;
      plates         = context.geometry.plates(schedule.plate_approach(t_new),
                                       schedule.plates_present(t_new));
      plate_velocity = -0.5 * schedule.approach_rate(t_new);
      // The ambient medium is held by the plates with a penalty far above
      // its own viscous resistance at the mesh size (and no more: a stiffer
      // forcing next to the sample would stiffen the sample too).
      penalty = parameters.ambient_plate_penalty *
                parameters.ambient_viscosity /
                (minimal_cell_size * minimal_cell_size);
      // The solid's plate stiffness: penalty factor E0 / h.
      surface_penalty =
        context.contact.normal_penalty(context.material.youngs_modulus,
                                       minimal_cell_size);

      StepStatus status;

      // 1. Stokes, with the fields of t_n.
      transported = fields;

      //    Iterated until the set of pushed sample points is fixed.
      //    Only the contact on the surface changes between the iterates.
      //    The iterative solver solves an iterate that follows a change of
      //    that set loosely (it only decides which points are pushed), and
      //    solves again to the tolerance once the set stays.  The step's
      //    first solve is to the tolerance where the last step's first set
      //    held (then it is likely the step's only solve), and loose after
      //    a step whose set changed (where the compression's contact zone
      //    grows, nearly every step; its tight first solve was half the
      //    step's FGMRES iterations).
      assemble_flow();
      krylov_iterations            = 0;
      const bool first_solve_loose = !first_set_held;
      first_set_held               = false;
      bool set_changed             = false;
      bool last_solve_loose        = false;
      for (contact_iterations = 1;; ++contact_iterations)
        {
          assemble_contact(contact_iterations == 1);
          const bool settled =
            contact_iterations > 1 && measures.switched_points == 0;
          set_changed = set_changed || measures.switched_points > 0;
          if (settled && !last_solve_loose)
            break;
          last_solve_loose = parameters.iterative_stokes && !settled &&
                             (contact_iterations > 1 || first_solve_loose);
          {
            TimerOutput::Scope scope(context.timer, "flow solve");
            if (parameters.iterative_stokes)
              {
                // The last iterate (or step) is the initial guess.
                flow_owned_solution               = flow_solution;
                const StokesSolver::Report report = iterative_flow_solver.solve(
                  flow_matrix, flow_owned_solution, flow_rhs, last_solve_loose);
                krylov_iterations += report.iterations;
                if (!report.converged)
                  {
                    std::ostringstream message;
                    message << "the iterative Stokes solver reached only "
                            << std::setprecision(3) << report.relative_residual
                            << " in " << report.iterations
                            << " iterations (Fluid solver/Maximum Stokes "
                               "solver iterations)";
                    status.summary = message.str();
                    return status;
                  }
              }
            else
              flow_solver.solve(flow_matrix, flow_owned_solution, flow_rhs);
          }
          flow_constraints.distribute(flow_owned_solution);
          flow_solution = flow_owned_solution;
          ++status.n_linear_iterations;
          if (!std::isfinite(flow_owned_solution.l2_norm()))
            {
              status.summary = "non-finite velocity";
              return status;
            }
          if (contact_iterations == parameters.max_contact_iterations)
            {
              status.summary = "the plates' active set did not settle in " +
                               std::to_string(contact_iterations) +
                               " Stokes solves";
              return status;
            }
        }
      status.n_nonlinear_iterations = contact_iterations;
      first_set_held                = !set_changed;
      active_set.remember();
      measure_ambient_forces(flow_solution);

      // A surface that moves more than a cell or so in the step lands
      // beyond the plates (the contact pushes the surface where it was at
      // t_n): at 300 um/s the paper scene's compression in one step ended a
      // cell through each plate with three times the solid's force.
      const double courant = interface_courant_number(flow_solution);
      if (courant > parameters.max_interface_courant)
        {
          std::ostringstream message;
          message << "the sample's surface would move " << std::setprecision(3)
                  << courant << " cells in the step (Fluid solver/Maximum "
                  << "interface Courant number = "
                  << parameters.max_interface_courant << ")";
          status.summary = message.str();
          return status;
        }

      // 2. Transport with the new velocity, 3. the tensors' local update with
      // its gradient, 4. the volume.
      transport(fields, transported, flow_solution);
      new_fields.level_set = transported.level_set;
      new_fields.update_tensors(transported,
                                law,
                                scalar_space,
                                mapping,
                                flow_dof_handler,
                                flow_solution,
                                smoothing_width(),
                                context.geometry.is_axisymmetric(),
                                context.timer);
      interface.keep_out_of_plates(new_fields.level_set, plates);
      interface.restore_volume(new_fields.level_set, plates);
      if (parameters.reinitialise_level_set)
        interface.reinitialise(new_fields.level_set);
      if (parameters.extend_tensors)
        new_fields.extend_tensors(scalar_space,
                                  context.geometry.is_axisymmetric(),
                                  context.timer);

      const auto [lowest, highest] =
        new_fields.tensor_eigenvalue_range(scalar_space,
                                           context.geometry.is_axisymmetric());
      if (!(lowest > 0) || !std::isfinite(highest))
        {
          status.summary = "elastic tensor lost positive definiteness";
          return status;
        }
      status.converged = true;
      status.summary =
        "Stokes solves " + std::to_string(status.n_linear_iterations) +
        (parameters.iterative_stokes ?
           " (" + std::to_string(krylov_iterations) + " FGMRES iterations)" :
           std::string()) +
        ", pushed surface points " + std::to_string(measures.active_points);
      return status;
    }



    template <int dim>
    void
    FluidModel<dim>::accept_time_step()
    {
      fields            = new_fields;
      old_flow_solution = flow_solution;
      if (parameters.interface_refinement > 0)
        adapt_mesh();
    }



    template <int dim>
    void
    FluidModel<dim>::reject_time_step()
    {
      flow_solution = old_flow_solution;
    }



    template <int dim>
    void
    FluidModel<dim>::add_statistics(IO::StatisticsTable &statistics)
    {
      const Geometry::SampleGeometry<dim> &geometry = context.geometry;
      const auto [lowest, highest] = interface.extent(fields.level_set);
      const double volume = interface.volume_and_area(fields.level_set).first;
      statistics.add_value("height",
                           geometry.height_from_extent(lowest, highest));
      // The plate acts on the sample's surface and on the ambient medium in
      // its region; force is the sum, since the ambient forcing next to the
      // sample carries part of the load, and ambient_force the ambient part
      // (a suction, negative, once the plate leaves the sample).
      statistics.add_value("force",
                           geometry.force_factor() *
                             (measures.surface.upper + measures.ambient.upper));
      statistics.add_value("section_force", section_force());
      statistics.add_value("ambient_force",
                           geometry.force_factor() * measures.ambient.upper);
      // With octant symmetry the lower plate is the upper one's mirror.
      statistics.add_value(
        "lower_plate_force",
        geometry.force_factor() *
          (measures.surface.reported_lower(geometry.is_reduced()) +
           measures.ambient.reported_lower(geometry.is_reduced())));
      const auto [left, right] = interface.extent(fields.level_set, 0);
      statistics.add_value("width", geometry.width_from_extent(left, right));
      statistics.add_value("volume", geometry.volume_factor() * volume);
      statistics.add_value("volume_change",
                           volume / interface.get_target_volume() - 1);
      const auto [smallest, largest] =
        fields.tensor_eigenvalue_range(scalar_space,
                                       context.geometry.is_axisymmetric());
      statistics.add_value("smallest_tensor_eigenvalue", smallest);
      statistics.add_value("largest_tensor_eigenvalue", largest);
      statistics.add_value("pushed_points", measures.active_points);
      // The sample's mean pressure (a drop at rest: the capillary pressure
      // jump, the ambient medium being at p = 0 on the open boundary) and
      // its largest speed (a drop at rest: the spurious currents).
      const SampleFlowMeasures flow = sample_flow_measures();
      statistics.add_value("mean_sample_pressure", flow.mean_pressure);
      statistics.add_value("max_sample_speed", flow.largest_speed);
      statistics.add_value("sample_velocity", flow.mean_vertical_velocity);
      statistics.add_value("dofs", flow_dof_handler.n_dofs());
      if (parameters.iterative_stokes)
        statistics.add_value("krylov_iterations", krylov_iterations);
    }



    template <int dim>
    void
    FluidModel<dim>::write_fields(const double t)
    {
      if (!context.field_output.enabled)
        return;
      DataOut<dim>             data_out;
      std::vector<std::string> flow_names(dim, "velocity");
      flow_names.emplace_back("pressure");
      std::vector<DataComponentInterpretation::DataComponentInterpretation>
        interpretation(
          dim, DataComponentInterpretation::component_is_part_of_vector);
      interpretation.push_back(
        DataComponentInterpretation::component_is_scalar);
      data_out.add_data_vector(flow_dof_handler,
                               flow_solution,
                               flow_names,
                               interpretation);
      data_out.add_data_vector(scalar_space.dof_handler(),
                               fields.level_set,
                               "level_set");
      for (unsigned int c = 0; c < n_tensor_components; ++c)
        {
          const auto index =
            SymmetricTensor<2, dim>::unrolled_to_component_indices(c);
          const std::string suffix =
            "_" + std::to_string(index[0]) + std::to_string(index[1]);
          data_out.add_data_vector(scalar_space.dof_handler(),
                                   fields.maxwell[c],
                                   "A1" + suffix);
          data_out.add_data_vector(scalar_space.dof_handler(),
                                   fields.total[c],
                                   "B" + suffix);
        }
      if (context.geometry.is_axisymmetric())
        {
          data_out.add_data_vector(scalar_space.dof_handler(),
                                   fields.maxwell_hoop,
                                   "A1_hoop");
          data_out.add_data_vector(scalar_space.dof_handler(),
                                   fields.total_hoop,
                                   "B_hoop");
        }
      const std::vector<double> q = cell_von_mises_stress();
      dealii::Vector<float>     von_mises(q.begin(), q.end());
      data_out.add_data_vector(von_mises, "von_mises");
      dealii::Vector<float> subdomain(context.triangulation.n_active_cells());
      subdomain = context.triangulation.locally_owned_subdomain();
      data_out.add_data_vector(subdomain, "subdomain");
      data_out.build_patches(mapping, context.field_output.n_subdivisions);
      context.field_output.write(data_out,
                                 t,
                                 context.run.output_directory,
                                 context.mpi_communicator);

      // The von Mises stress and the level set once more, one row per cell
      // at its centre (the last one written is the end time's).
      std::vector<IO::CellSample<dim>> samples;
      for (const auto &cell :
           scalar_space.dof_handler().active_cell_iterators())
        if (cell->is_locally_owned())
          {
            double phi = 0;
            for (const unsigned int v : cell->vertex_indices())
              phi += fields.level_set(cell->vertex_dof_index(v, 0)) /
                     cell->n_vertices();
            samples.push_back(
              {cell->center(), {q[cell->active_cell_index()], phi}});
          }
      IO::write_cell_table(context.run.output_directory +
                             "/von_mises_cells.csv",
                           {"von_mises", "level_set"},
                           samples,
                           context.mpi_communicator);
    }



    template class FluidModel<2>;
    template class FluidModel<3>;

    namespace
    {
      const ModelRegistration<FluidModel>
        registration("fluid",
                     "Eulerian viscoelastic fluid with a free surface",
                     {"Young's modulus", "Alpha", "Relaxation time", "Beta"});
    }
  } // namespace Fluid
} // namespace Spheroid
