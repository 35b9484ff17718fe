// Sensitivities of the solid's discrete solution with respect to Material
// entries, by direct differentiation of the time-stepping scheme.
//
// At the converged state u of a step, R(u, h, p) = 0 with h the history at
// the step's start; differentiating gives
//   K du/dp = -(dR/dp + dR/dh dh/dp),
// with K the tangent at u, factorised once for all entries.  The right-hand
// side is the directional derivative of the residual along (p, dh/dp),
// taken as a difference of two assemblies at one small step eps: the
// assembly code stays the one source of the residual.  The history's own
// derivative follows the same way from the law's update,
//   dh_new/dp = (H(u + eps du/dp, h + eps dh/dp, p + eps) - H(u, h, p)) / eps,
// and so do the force (which also depends on E0 through the plates'
// penalty) and the height.  With sticking plates the history also holds
// the anchors (where each surface point touched) and, for a point that
// touches in this step, the accepted displacement it anchors at; both move
// with their derivatives.  Each entry costs two residual assemblies and
// one back-substitution a step, against two whole forward runs for a
// central difference.

#include <deal.II/base/timer.h>

#include <spheroid/solid/solid_model.h>

#include <cmath>

namespace Spheroid
{
  namespace Solid
  {
    using namespace dealii;

    namespace
    {
      /// The field of @p material that Material entry @p entry sets.
      double &
      entry_value(MaterialParameters &material, const std::string &entry)
      {
        if (entry == "Young's modulus")
          return material.youngs_modulus;
        if (entry == "Alpha")
          return material.alpha;
        if (entry == "Relaxation time")
          return material.relaxation_time;
        AssertThrow(false,
                    ExcMessage("The solid has no sensitivity with respect to "
                               "Material/" +
                               entry + "."));
        return material.youngs_modulus;
      }

      /// (a - b) / eps.
      ViscoelasticState<3>
      difference_quotient(const ViscoelasticState<3> &a,
                          const ViscoelasticState<3> &b,
                          const double                eps)
      {
        ViscoelasticState<3> quotient = add_scaled(a, -1., b);
        for (auto &tensor : quotient.internal_tensors)
          tensor /= eps;
        quotient.inverse_right_cauchy_green /= eps;
        return quotient;
      }

      /// Relative step of the directional differences: small against the
      /// curvature of the residual in (p, h), large against its round-off.
      constexpr double relative_step = 1e-7;
    } // namespace



    template <int dim>
    bool
    SolidModel<dim>::provides_sensitivities() const
    {
      return true;
    }



    template <int dim>
    void
    SolidModel<dim>::enable_sensitivities(
      const std::vector<std::string> &entries)
    {
      MaterialParameters probe = context.material;
      for (const std::string &entry : entries)
        entry_value(probe, entry);
      sensitivity_entries = entries;
      force_derivatives.assign(entries.size(), 0.);
      height_derivatives.assign(entries.size(), 0.);
      state_derivatives.clear();
      solution_derivatives.clear();
      old_solution_derivatives.clear();
    }



    template <int dim>
    std::vector<double>
    SolidModel<dim>::force_sensitivities() const
    {
      return force_derivatives;
    }



    template <int dim>
    std::vector<double>
    SolidModel<dim>::height_sensitivities() const
    {
      return height_derivatives;
    }



    template <int dim>
    void
    SolidModel<dim>::compute_sensitivities()
    {
      TimerOutput::Scope scope(context.timer, "sensitivities");
      const unsigned int n_entries = sensitivity_entries.size();

      // The stored states are those at the step's start; their derivatives
      // start at zero (the initial state does not depend on the material).
      std::vector<std::shared_ptr<QuadraturePointHistory<dim>>> points;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const auto &point : history.get_data(cell))
            points.push_back(point);
      if (state_derivatives.empty())
        {
          ViscoelasticState<3> zero = law.initial_state();
          zero                      = add_scaled(zero, -1., zero);
          state_derivatives.assign(points.size(),
                                   std::vector<ViscoelasticState<3>>(n_entries,
                                                                     zero));
        }
      std::vector<ViscoelasticState<3>> stored;
      for (const auto &point : points)
        stored.push_back(point->state);
      if (old_solution_derivatives.empty())
        {
          Vector zero(locally_owned_dofs, context.mpi_communicator);
          old_solution_derivatives.assign(n_entries, zero);
          solution_derivatives.assign(n_entries, zero);
        }

      // The sticking plates' history: the anchors of the surface points
      // that have one.
      std::vector<std::shared_ptr<SurfacePointHistory<dim>>> anchored;
      if (context.contact.friction == Contact::Friction::sticking)
        for (const auto &cell : dof_handler.active_cell_iterators())
          if (cell->is_locally_owned() && cell->at_boundary())
            for (const auto &point : surface_history.get_data(cell))
              if (point->has_anchor)
                anchored.push_back(point);
      std::vector<Point<dim>> stored_anchors;
      for (const auto &point : anchored)
        stored_anchors.push_back(point->anchor);
      const Vector stored_old_solution = old_solution;

      const Vector             converged    = solution_owned;
      const double             base_penalty = normal_penalty;
      const ViscoelasticLaw<3> base_law     = law;

      // The tangent at the converged state, factorised for all entries.
      assemble(true);
      const StateMeasures base_measures = measures;
      const Vector        base_rhs      = system_rhs;
      direct_solver.solve(system_matrix, newton_update, system_rhs, true);
      const std::vector<ViscoelasticState<3>> base_states =
        updated_states(solution, base_law, -1, 0);

      std::vector<std::vector<ViscoelasticState<3>>> new_derivatives =
        state_derivatives;
      for (unsigned int k = 0; k < n_entries; ++k)
        {
          MaterialParameters perturbed = context.material;
          double      &value = entry_value(perturbed, sensitivity_entries[k]);
          const double eps   = relative_step * std::max(std::abs(value), 1.);
          value += eps;
          ViscoelasticLaw<3> step_law(perturbed);
          step_law.set_time_step(step_length);
          const double penalty =
            context.contact.normal_penalty(perturbed.youngs_modulus,
                                           penalty_cell_size);

          // -(dR/dp + dR/dh dh/dp) along the entry: the residual with the
          // material, the penalty and the step's initial history moved.
          for (unsigned int i = 0; i < points.size(); ++i)
            points[i]->state =
              add_scaled(stored[i], eps, state_derivatives[i][k]);
          for (unsigned int i = 0; i < anchored.size(); ++i)
            if (k < anchored[i]->anchor_derivatives.size())
              anchored[i]->anchor =
                stored_anchors[i] + eps * anchored[i]->anchor_derivatives[k];
          if (context.contact.friction == Contact::Friction::sticking)
            {
              Vector moved_old(locally_owned_dofs, context.mpi_communicator);
              moved_old = stored_old_solution;
              moved_old.add(eps, old_solution_derivatives[k]);
              old_solution = moved_old;
            }
          law            = step_law;
          normal_penalty = penalty;
          assemble(false);
          law            = base_law;
          normal_penalty = base_penalty;
          for (unsigned int i = 0; i < points.size(); ++i)
            points[i]->state = stored[i];
          for (unsigned int i = 0; i < anchored.size(); ++i)
            anchored[i]->anchor = stored_anchors[i];
          old_solution = stored_old_solution;
          system_rhs -= base_rhs;
          system_rhs /= eps;

          direct_solver.solve(system_matrix, newton_update, system_rhs, false);
          constraints.distribute(newton_update);
          solution_derivatives[k] = newton_update;

          // The force is piecewise linear in u, so it is differentiated
          // along du/dp with a step that moves the surface by a thousandth
          // of the deepest penetration: far above the round-off of
          // positions, below a change of the contact set.  At fixed u it is
          // proportional to the penalty.  The height, the extent of the
          // nodes, changes its extreme node between contact nodes that lie
          // within a penetration of each other, so it takes the rate of the
          // extreme nodes themselves (height_rate()).
          const double update_size = displacement_update_size();
          Vector       moved       = converged;
          force_derivatives[k]     = base_measures.plate_forces.upper *
                                 (penalty - base_penalty) /
                                 (eps * base_penalty);
          height_derivatives[k] = height_rate(newton_update);
          if (update_size > 0)
            {
              const double step = 1e-3 *
                                  std::max(base_measures.max_penetration,
                                           1e-12 * context.geometry.radius) /
                                  update_size;
              moved.add(step, newton_update);
              set_solution(moved);
              force_derivatives[k] +=
                (plate_forces().upper - base_measures.plate_forces.upper) /
                step;
              moved = converged;
              moved.add(eps, newton_update);
            }
          force_derivatives[k] *= context.geometry.force_factor();
          set_solution(moved);

          const std::vector<ViscoelasticState<3>> moved_states =
            updated_states(solution, step_law, k, eps);
          for (unsigned int i = 0; i < points.size(); ++i)
            new_derivatives[i][k] =
              difference_quotient(moved_states[i], base_states[i], eps);
          set_solution(converged);
        }

      state_derivatives = std::move(new_derivatives);
      measures          = base_measures;
    }



    template class SolidModel<2>;
    template class SolidModel<3>;
  } // namespace Solid
} // namespace Spheroid
