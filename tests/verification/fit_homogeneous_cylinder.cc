// Fits the solid to data it did not make: the exact solution of its law for
// a cylinder compressed homogeneously between frictionless plates
// (Verification::HomogeneousCompression, an independent ODE integration),
// sampled every second over compression, hold and slow release.  Started
// twice off in each parameter, the fit of Young's modulus, Alpha and
// Relaxation time must recover the true values within 0.5 %, and their 95 %
// intervals must be tight (standard errors below 1 %): noise-free data
// leave only the discretisation's misfit.

#include "verification_tools.h"

#include <spheroid/fit/curve_fit.h>

#include <fstream>
#include <iomanip>

using namespace dealii;

const std::string cylinder_scene = R"(
  set Dimension = 2
  set Output directory = fit
  subsection Geometry
    set Shape = cylinder
    set Symmetry = axisymmetric
    set Radius = 100e-6
    set Height = 200e-6
    set Global refinement = 1
  end
  subsection Loading
    set Compression time = 12
    set Hold time = 20
    set End time = 44
  end
  subsection Contact
    set Penalty factor = 10000
  end
  subsection Output
    set Write fields = false
  end
)";

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                    logfile("output");
  deallog.attach(logfile);
  deallog.depth_console(0);

  const double                                      R = 100e-6, H0 = 200e-6;
  const std::vector<std::pair<std::string, double>> truth = {
    {"Young's modulus", 9e3}, {"Alpha", 0.2}, {"Relaxation time", 10}};

  {
    ParameterHandler prm;
    Testing::parse(prm, cylinder_scene);
    Spheroid::MaterialParameters material;
    material.parse_parameters(prm);
    Spheroid::Loading::LoadingSchedule schedule;
    schedule.parse_parameters(prm);
    std::vector<double> times;
    for (unsigned int i = 0; i <= 44; ++i)
      times.push_back(i);
    const auto exact = Spheroid::Verification::HomogeneousCompression(
                         material, schedule, false, H0, numbers::PI * R * R)
                         .solve(times);
    std::ofstream data("exact.csv");
    data << "time,force,height\n" << std::setprecision(15);
    for (const auto &state : exact)
      data << state.time << "," << state.force << "," << state.height << "\n";
  }

  ParameterHandler prm;
  Testing::parse(prm, cylinder_scene + R"(
    subsection Material
      set Young's modulus = 18e3
      set Alpha = 0.4
      set Relaxation time = 20
    end
    subsection Fit
      set Measured data = exact.csv
    end)");
  const Spheroid::Fit::FitReport report =
    Spheroid::Fit::run_fit<2>(prm, MPI_COMM_WORLD);

  deallog << "converged: " << (report.result.converged ? "yes" : "no")
          << std::endl;
  for (unsigned int k = 0; k < truth.size(); ++k)
    {
      const auto &[name, value] = truth[k];
      Testing::check_below(name + ": |fitted / true - 1|",
                           std::abs(report.result.values[k] / value - 1),
                           5e-3);
      Testing::check_below(name + ": standard error / value",
                           report.result.standard_errors[k] / value,
                           1e-2);
    }
}
