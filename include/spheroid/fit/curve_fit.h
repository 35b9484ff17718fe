#ifndef spheroid_fit_curve_fit_h
#define spheroid_fit_curve_fit_h

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <spheroid/fit/fit_parameters.h>
#include <spheroid/fit/least_squares.h>
#include <spheroid/fit/measured_curve.h>

#include <string>
#include <vector>

namespace Spheroid
{
  namespace Fit
  {
    /// Whether the parameters in @p prm make the run a fit.
    bool
    is_fit(dealii::ParameterHandler &prm);

    /// A finished fit, as fit.csv and fit.txt report it.
    struct FitReport
    {
      std::vector<std::string> names;
      LeastSquaresResult       result;
      MeasuredCurve            curve;
      bool                     with_height = false;
      double                   force_noise = 0, height_noise = 0;
      bool                     force_noise_estimated  = false;
      bool                     height_noise_estimated = false;
      /// The fitted model at the measured times [N], [m].
      std::vector<double> fitted_force, fitted_height;
      double              wall_time = 0; ///< [s]
      unsigned int        n_groups  = 1; ///< forward runs computed at once
      /// The Jacobian from the model's sensitivities (else differences).
      bool exact_derivatives = false;
    };

    /**
     * The fit of the Material entries that subsection Fit names to its
     * Measured data, by forward runs of the scene of @p prm (each in
     * <Output directory>/fit-runs/, fields and checkpoints off, groups of
     * Ranks per forward run ranks computing the runs of a Jacobian
     * concurrently).  Afterwards the scene runs once more with the fitted
     * values and the file's own output settings, and rank 0 writes fit.csv,
     * fit.txt, fit-curve.csv and fit_history.csv beside its
     * statistics.csv.  Throws naming
     * the entry on bad input, and if the starting point's run fails.
     */
    template <int dim>
    FitReport
    run_fit(dealii::ParameterHandler &prm, const MPI_Comm mpi_communicator);

    /// Checks the Fit entries and reads the data (spheroid --validate).
    void
    validate_fit(dealii::ParameterHandler &prm);

    /// A robust estimate of the noise in @p values at @p times: the median
    /// distance of each point from the line through its neighbours, scaled
    /// to a standard deviation for white noise.
    double
    estimate_noise(const std::vector<double> &times,
                   const std::vector<double> &values);
  } // namespace Fit
} // namespace Spheroid

#endif
