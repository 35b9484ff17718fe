#ifndef spheroid_fit_least_squares_h
#define spheroid_fit_least_squares_h

#include <functional>
#include <string>
#include <vector>

namespace Spheroid
{
  namespace Fit
  {
    /// Residual vectors for a batch of parameter vectors, in the batch's
    /// order; an empty vector marks a run that failed.  The batch lets the
    /// caller compute its runs concurrently.
    using BatchEvaluator = std::function<std::vector<std::vector<double>>(
      const std::vector<std::vector<double>> &)>;

    /// A bounded nonlinear least-squares problem: minimise the sum of the
    /// squared residuals (already divided by their noise levels).
    struct LeastSquaresProblem
    {
      std::vector<std::string> names;
      std::vector<double>      start, lower, upper;
      unsigned int             n_residuals    = 0;
      unsigned int             max_iterations = 50;
      /// Also the profile-likelihood intervals (a fit of the others for
      /// each trial value of each parameter).
      bool           profile_intervals = false;
      BatchEvaluator evaluate;
      /// If set, the residuals and their Jacobian (jacobian[k][i] =
      /// d residual_i / d parameter_k) from one run; false if it failed.
      /// Used instead of differences of evaluate() wherever a Jacobian is
      /// needed.
      std::function<bool(const std::vector<double> &,
                         std::vector<double> &,
                         std::vector<std::vector<double>> &)>
        evaluate_with_jacobian;
      /// Receives one line per iteration.
      std::function<void(const std::string &)> report;
    };

    /// One iteration of the optimiser.
    struct IterationRecord
    {
      unsigned int        iteration      = 0;
      double              sum_of_squares = 0;
      double              step_norm      = 0; ///< of the scaled parameters
      bool                accepted       = false;
      std::vector<double> values; ///< the parameters after the iteration
    };

    /// The optimum and what the Jacobian there says about it.
    struct LeastSquaresResult
    {
      std::vector<IterationRecord> history;
      std::vector<double>          values;
      /// Standard errors scaled by the residual variance; +inf where the
      /// data do not determine the parameter (a singular Jacobian).
      std::vector<double> standard_errors;
      /// Linearised 95 % intervals: value -+ t standard error.
      std::vector<double> lower_95, upper_95;
      /// Profile-likelihood 95 % intervals (with profile_intervals): the
      /// values of each parameter at which the others, fitted again, raise
      /// the sum of squares by s^2 t^2; a bound where it never rises so far.
      std::vector<double>              profile_lower_95, profile_upper_95;
      std::vector<std::vector<double>> correlation;
      bool                             identifiable = true;
      std::vector<bool>                at_bound;
      double                           sum_of_squares    = 0;
      double                           residual_variance = 0;
      unsigned int                     iterations        = 0;
      unsigned int                     forward_runs      = 0;
      bool                             converged         = false;
      std::string                      termination;
    };

    /**
     * Solves @p problem with Ceres' trust-region Levenberg-Marquardt method
     * within the bounds, the parameters scaled by their starting values,
     * the Jacobian from evaluate_with_jacobian if given, else by central
     * differences (one-sided at a bound).  The
     * covariance is s^2 (J^T J)^-1 at the optimum with s^2 the residual
     * variance, sum of squares / (n - p); the 95 % intervals take Student's
     * t with n - p degrees of freedom.  The profile-likelihood intervals
     * follow the same threshold without linearising the model.
     */
    LeastSquaresResult
    solve_least_squares(const LeastSquaresProblem &problem);
  } // namespace Fit
} // namespace Spheroid

#endif
