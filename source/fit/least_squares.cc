#include <spheroid/fit/least_squares.h>

#include <boost/math/distributions/students_t.hpp>

#include <ceres/ceres.h>
#include <ceres/covariance.h>
#include <ceres/manifold.h>

#include <cmath>
#include <deque>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace Spheroid
{
  namespace Fit
  {
    namespace
    {
      /**
       * The residuals as a Ceres cost of one parameter block, the
       * parameters scaled (y = x / scale) so that the trust region and the
       * difference steps see numbers of order one.  The last evaluations
       * are kept (remembered()).
       */
      class CurveCost : public ceres::CostFunction
      {
      public:
        /// @p held: the parameter that a profile keeps fixed (its
        /// Jacobian column is left zero), or -1.
        CurveCost(const LeastSquaresProblem &problem,
                  const std::vector<double> &scale,
                  const int                  held = -1)
          : problem(problem)
          , scale(scale)
          , held(held)
        {
          set_num_residuals(problem.n_residuals);
          mutable_parameter_block_sizes()->push_back(scale.size());
        }

        bool
        Evaluate(double const *const *parameters,
                 double              *residuals,
                 double             **jacobians) const override
        {
          const unsigned int  p = scale.size();
          const unsigned int  n = problem.n_residuals;
          std::vector<double> y(parameters[0], parameters[0] + p);
          const bool          want_jacobian = jacobians && jacobians[0];
          const auto          answer        = [&](const Evaluation &known) {
            std::copy(known.residuals.begin(),
                      known.residuals.end(),
                      residuals);
            if (want_jacobian)
              std::copy(known.jacobian.begin(),
                        known.jacobian.end(),
                        jacobians[0]);
            return true;
          };
          Evaluation *known = remembered(y);
          if (known && (!want_jacobian || known->has_jacobian))
            return answer(*known);

          if (problem.evaluate_with_jacobian)
            {
              // The sensitivities cost a fraction of a run, so every point
              // gets its Jacobian: most trial points are accepted.
              std::vector<double>              r;
              std::vector<std::vector<double>> jacobian;
              ++forward_runs;
              if (!problem.evaluate_with_jacobian(physical(y), r, jacobian) ||
                  r.size() != n)
                return false;
              Evaluation &point = remember(y);
              point.residuals   = r;
              point.jacobian.resize(n * p);
              for (unsigned int i = 0; i < n; ++i)
                for (unsigned int k = 0; k < p; ++k)
                  point.jacobian[i * p + k] =
                    (static_cast<int>(k) == held ? 0 :
                                                   jacobian[k][i] * scale[k]);
              point.has_jacobian = true;
              return answer(point);
            }

          // The batch: the point unless its residuals are known, then for
          // each parameter the points a step above and below it that the
          // bounds allow.
          std::vector<std::vector<double>> batch;
          if (!known)
            batch.push_back(physical(y));
          std::vector<double> step(p);
          std::vector<int>    above(p, -1), below(p, -1);
          if (want_jacobian)
            for (unsigned int k = 0; k < p; ++k)
              if (static_cast<int>(k) != held)
                {
                  step[k] = relative_step * std::max(std::abs(y[k]), 1e-2);
                  std::vector<double> shifted = y;
                  if (y[k] + step[k] <= problem.upper[k] / scale[k])
                    {
                      shifted[k] = y[k] + step[k];
                      above[k]   = batch.size();
                      batch.push_back(physical(shifted));
                    }
                  if (y[k] - step[k] >= problem.lower[k] / scale[k])
                    {
                      shifted[k] = y[k] - step[k];
                      below[k]   = batch.size();
                      batch.push_back(physical(shifted));
                    }
                }
          const std::vector<std::vector<double>> results =
            problem.evaluate(batch);
          forward_runs += batch.size();
          if (!known)
            {
              if (results[0].size() != n)
                return false;
              known               = &remember(y);
              known->residuals    = results[0];
              known->has_jacobian = false;
            }
          const std::vector<double> &base = known->residuals;
          if (!want_jacobian)
            return answer(*known);

          std::vector<double> J(n * p);
          for (unsigned int k = 0; k < p; ++k)
            {
              if (static_cast<int>(k) == held)
                continue;
              const bool up   = above[k] >= 0 && results[above[k]].size() == n;
              const bool down = below[k] >= 0 && results[below[k]].size() == n;
              if (!up && !down)
                return false;
              const std::vector<double> &plus = up ? results[above[k]] : base;
              const std::vector<double> &minus =
                down ? results[below[k]] : base;
              const double width = (up ? step[k] : 0) + (down ? step[k] : 0);
              for (unsigned int i = 0; i < n; ++i)
                J[i * p + k] = (plus[i] - minus[i]) / width;
            }
          known->jacobian     = std::move(J);
          known->has_jacobian = true;
          return answer(*known);
        }

        std::vector<double>
        physical(const std::vector<double> &y) const
        {
          std::vector<double> x(y.size());
          for (unsigned int k = 0; k < y.size(); ++k)
            x[k] = y[k] * scale[k];
          return x;
        }

        mutable unsigned int forward_runs = 0;

      private:
        /// Central differences of this relative step balance the truncation
        /// error (step^2) against the forward runs' own tolerance (1e-8
        /// relative, divided by the step).
        static constexpr double relative_step = 1e-4;

        const LeastSquaresProblem &problem;
        const std::vector<double>  scale;
        const int                  held;

        /// A point's residuals and, once computed, its Jacobian.
        struct Evaluation
        {
          std::vector<double> point, residuals, jacobian;
          bool                has_jacobian = false;
        };

        /// The evaluation of @p y if it is remembered, else nullptr.
        Evaluation *
        remembered(const std::vector<double> &y) const
        {
          for (Evaluation &evaluation : cache)
            if (evaluation.point == y)
              return &evaluation;
          return nullptr;
        }

        /// A new evaluation of @p y, the oldest one forgotten.
        Evaluation &
        remember(const std::vector<double> &y) const
        {
          cache.push_front(Evaluation());
          if (cache.size() > 2)
            cache.pop_back();
          cache.front().point = y;
          return cache.front();
        }

        /// The last two points evaluated: Ceres asks again for the trial
        /// point it has just evaluated, and the covariance asks for the
        /// optimum after the last trial point, which was rejected.
        mutable std::deque<Evaluation> cache;
      };



      /// One line per iteration: cost and the parameters.
      class ProgressReport : public ceres::IterationCallback
      {
      public:
        ProgressReport(const LeastSquaresProblem &problem,
                       const std::vector<double> &y,
                       const CurveCost           &cost)
          : problem(problem)
          , y(y)
          , cost(cost)
        {}

        ceres::CallbackReturnType
        operator()(const ceres::IterationSummary &summary) override
        {
          history.push_back({static_cast<unsigned int>(summary.iteration),
                             2 * summary.cost,
                             summary.step_norm,
                             summary.step_is_successful,
                             cost.physical(y)});
          if (problem.report)
            {
              std::ostringstream line;
              line << "fit iteration " << std::setw(3) << summary.iteration
                   << "  sum of squares " << std::setprecision(6)
                   << 2 * summary.cost << " ";
              const std::vector<double> x = cost.physical(y);
              for (unsigned int k = 0; k < x.size(); ++k)
                line << " " << problem.names[k] << " = " << std::setprecision(6)
                     << x[k];
              line << (summary.step_is_successful ? "" : "  (step rejected)");
              problem.report(line.str());
            }
          return ceres::SOLVER_CONTINUE;
        }

        std::vector<IterationRecord> history;

      private:
        const LeastSquaresProblem &problem;
        const std::vector<double> &y;
        const CurveCost           &cost;
      };


      /// Solver settings shared by the fit and its profiles.
      ceres::Solver::Options
      solver_options(const unsigned int max_iterations)
      {
        ceres::Solver::Options options;
        options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
        options.linear_solver_type         = ceres::DENSE_QR;
        options.max_num_iterations         = max_iterations;
        options.function_tolerance         = 1e-10;
        options.parameter_tolerance        = 1e-8;
        options.gradient_tolerance         = 1e-12;
        options.num_threads                = 1;
        options.logging_type               = ceres::SILENT;
        return options;
      }



      /**
       * The profile of parameter @p k: the least sum of squares with y_k
       * held at @p value and the others fitted again, from @p y (which
       * returns the minimiser, the next profile point's start).  +inf if
       * the run there fails.
       */
      double
      profile_sum_of_squares(const LeastSquaresProblem &problem,
                             const std::vector<double> &scale,
                             const unsigned int         k,
                             const double               value,
                             std::vector<double>       &y,
                             unsigned int              &forward_runs)
      {
        const unsigned int p = scale.size();
        y[k]                 = value;
        auto          *cost  = new CurveCost(problem, scale, k);
        ceres::Problem ceres_problem;
        ceres_problem.AddResidualBlock(cost, nullptr, y.data());
        double sum_of_squares = std::numeric_limits<double>::infinity();
        if (p == 1)
          {
            // Nothing left to fit: the profile is the sum of squares.
            double cost_value = 0;
            if (ceres_problem.Evaluate(ceres::Problem::EvaluateOptions(),
                                       &cost_value,
                                       nullptr,
                                       nullptr,
                                       nullptr))
              sum_of_squares = 2 * cost_value;
          }
        else
          {
            ceres_problem.SetManifold(y.data(),
                                      new ceres::SubsetManifold(p, {int(k)}));
            for (unsigned int j = 0; j < p; ++j)
              if (j != k)
                {
                  ceres_problem.SetParameterLowerBound(
                    y.data(), j, problem.lower[j] / scale[j]);
                  ceres_problem.SetParameterUpperBound(
                    y.data(), j, problem.upper[j] / scale[j]);
                }
            ceres::Solver::Summary summary;
            ceres::Solve(solver_options(problem.max_iterations),
                         &ceres_problem,
                         &summary);
            if (summary.IsSolutionUsable())
              sum_of_squares = 2 * summary.final_cost;
          }
        forward_runs += cost->forward_runs;
        return sum_of_squares;
      }



      /**
       * Where the profile of parameter @p k, going from the optimum @p y in
       * the direction @p direction, first rises by @p rise above
       * @p minimum: bracketed from the linearised bound outwards, then
       * narrowed by regula falsi (Illinois) to 2 % of @p rise; the bound if
       * it never rises so far.
       */
      double
      profile_crossing(const LeastSquaresProblem &problem,
                       const std::vector<double> &scale,
                       const std::vector<double> &y_optimum,
                       const unsigned int         k,
                       const int                  direction,
                       const double               linear_width,
                       const double               minimum,
                       const double               rise,
                       unsigned int              &forward_runs)
      {
        const double bound =
          (direction > 0 ? problem.upper[k] : problem.lower[k]) / scale[k];
        const double        optimum = y_optimum[k];
        std::vector<double> y       = y_optimum;
        const auto          excess  = [&](const double value) {
          return profile_sum_of_squares(
                   problem, scale, k, value, y, forward_runs) -
                 minimum - rise;
        };
        // Bracket: inside (excess < 0) at the optimum, outside further out.
        double inside = optimum, inside_excess = -rise;
        double outside        = optimum + direction * linear_width;
        double outside_excess = 0;
        for (unsigned int expansion = 0;; ++expansion)
          {
            if ((outside - bound) * direction >= 0)
              {
                outside        = bound;
                outside_excess = excess(outside);
                if (outside_excess <= 0)
                  return bound * scale[k];
                break;
              }
            outside_excess = excess(outside);
            if (outside_excess > 0 || expansion == 6)
              break;
            inside        = outside;
            inside_excess = outside_excess;
            outside       = optimum + 2 * (outside - optimum);
          }
        if (outside_excess <= 0)
          return outside * scale[k];
        // A failed run (infinite excess) counts as outside; bisect then.
        for (unsigned int iteration = 0; iteration < 12; ++iteration)
          {
            const double value = std::isfinite(outside_excess) ?
                                   inside - inside_excess * (outside - inside) /
                                              (outside_excess - inside_excess) :
                                   0.5 * (inside + outside);
            const double e     = excess(value);
            if (std::abs(e) < 0.02 * rise)
              return value * scale[k];
            if (e < 0)
              {
                inside        = value;
                inside_excess = e;
                outside_excess *= 0.5;
              }
            else
              {
                outside        = value;
                outside_excess = e;
                inside_excess *= 0.5;
              }
          }
        return 0.5 * (inside + outside) * scale[k];
      }
    } // namespace



    LeastSquaresResult
    solve_least_squares(const LeastSquaresProblem &problem)
    {
      const unsigned int p = problem.start.size();
      const unsigned int n = problem.n_residuals;
      if (n <= p)
        throw std::invalid_argument("a fit of " + std::to_string(p) +
                                    " parameters needs more than " +
                                    std::to_string(p) + " residuals");

      std::vector<double> scale(p), y(p, 1.);
      for (unsigned int k = 0; k < p; ++k)
        {
          scale[k] = (problem.start[k] != 0 ? std::abs(problem.start[k]) : 1);
          y[k]     = problem.start[k] / scale[k];
        }

      // Ceres owns the cost function and deletes it with the problem.
      auto          *cost = new CurveCost(problem, scale);
      ceres::Problem ceres_problem;
      ceres_problem.AddResidualBlock(cost, nullptr, y.data());
      for (unsigned int k = 0; k < p; ++k)
        {
          ceres_problem.SetParameterLowerBound(y.data(),
                                               k,
                                               problem.lower[k] / scale[k]);
          ceres_problem.SetParameterUpperBound(y.data(),
                                               k,
                                               problem.upper[k] / scale[k]);
        }

      ProgressReport         progress(problem, y, *cost);
      ceres::Solver::Options options = solver_options(problem.max_iterations);
      options.update_state_every_iteration = true;
      options.callbacks.push_back(&progress);
      ceres::Solver::Summary summary;
      ceres::Solve(options, &ceres_problem, &summary);

      LeastSquaresResult result;
      result.history        = progress.history;
      result.values         = cost->physical(y);
      result.iterations     = summary.iterations.size() - 1;
      result.converged      = (summary.termination_type == ceres::CONVERGENCE);
      result.termination    = summary.message;
      result.sum_of_squares = 2 * summary.final_cost;
      result.residual_variance = result.sum_of_squares / (n - p);
      result.at_bound.resize(p);
      for (unsigned int k = 0; k < p; ++k)
        result.at_bound[k] =
          std::abs(result.values[k] - problem.lower[k]) <= 1e-6 * scale[k] ||
          std::abs(result.values[k] - problem.upper[k]) <= 1e-6 * scale[k];

      // (J^T J)^-1 of the scaled parameters; DENSE_SVD refuses a Jacobian
      // whose reciprocal condition number is below 1e-14 instead of
      // inverting it.
      ceres::Covariance::Options covariance_options;
      covariance_options.algorithm_type = ceres::DENSE_SVD;
      covariance_options.num_threads    = 1;
      ceres::Covariance   covariance(covariance_options);
      std::vector<double> block(p * p);
      result.identifiable =
        covariance.Compute({std::make_pair(y.data(), y.data())},
                           &ceres_problem) &&
        covariance.GetCovarianceBlock(y.data(), y.data(), block.data());
      result.forward_runs = cost->forward_runs;

      const double t_quantile = boost::math::quantile(boost::math::complement(
        boost::math::students_t_distribution<double>(n - p), 0.025));
      const double infinity   = std::numeric_limits<double>::infinity();
      result.standard_errors.assign(p, infinity);
      result.correlation.assign(p, std::vector<double>(p, 0.));
      for (unsigned int i = 0; i < p; ++i)
        {
          if (result.identifiable)
            result.standard_errors[i] =
              scale[i] * std::sqrt(result.residual_variance * block[i * p + i]);
          for (unsigned int j = 0; j < p; ++j)
            result.correlation[i][j] =
              result.identifiable ?
                block[i * p + j] /
                  std::sqrt(block[i * p + i] * block[j * p + j]) :
                (i == j ? 1. : 0.);
        }
      if (problem.profile_intervals)
        {
          const double rise =
            result.residual_variance * t_quantile * t_quantile;
          for (unsigned int k = 0; k < p; ++k)
            {
              // Outwards from the linearised bound (or a tenth of the start
              // where the Jacobian says nothing).
              const double width =
                result.identifiable ?
                  t_quantile * result.standard_errors[k] / scale[k] :
                  0.1;
              result.profile_lower_95.push_back(
                profile_crossing(problem,
                                 scale,
                                 y,
                                 k,
                                 -1,
                                 width,
                                 result.sum_of_squares,
                                 rise,
                                 result.forward_runs));
              result.profile_upper_95.push_back(
                profile_crossing(problem,
                                 scale,
                                 y,
                                 k,
                                 +1,
                                 width,
                                 result.sum_of_squares,
                                 rise,
                                 result.forward_runs));
              if (problem.report)
                {
                  std::ostringstream line;
                  line << "profile of " << problem.names[k] << ": ["
                       << result.profile_lower_95.back() << ", "
                       << result.profile_upper_95.back() << "]";
                  problem.report(line.str());
                }
            }
        }
      for (unsigned int k = 0; k < p; ++k)
        {
          const double half_width = t_quantile * result.standard_errors[k];
          result.lower_95.push_back(result.identifiable ?
                                      result.values[k] - half_width :
                                      problem.lower[k]);
          result.upper_95.push_back(result.identifiable ?
                                      result.values[k] + half_width :
                                      problem.upper[k]);
        }
      return result;
    }
  } // namespace Fit
} // namespace Spheroid
