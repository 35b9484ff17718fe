#ifndef spheroid_fit_curve_fit_h
#define spheroid_fit_curve_fit_h

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <spheroid/fit/fit_parameters.h>
#include <spheroid/fit/fit_report.h>

#include <string>
#include <vector>

namespace Spheroid
{
  namespace Fit
  {
    /// Whether the parameters in @p prm make the run a fit.
    bool
    is_fit(dealii::ParameterHandler &prm);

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
