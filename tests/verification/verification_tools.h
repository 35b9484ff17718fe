// Helpers shared by the verification tests: run a scene given as .prm text
// and compare its statistics with a reference curve.
#ifndef spheroid_tests_verification_tools_h
#define spheroid_tests_verification_tools_h

#include <deal.II/base/logstream.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <spheroid/core/material_parameters.h>
#include <spheroid/core/simulator.h>
#include <spheroid/io/statistics_table.h>
#include <spheroid/loading/loading_schedule.h>
#include <spheroid/verification/homogeneous_compression.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

namespace Testing
{
  using namespace dealii;

  /// Parses @p prm_text (entries of the contract) into a handler that knows
  /// every entry.
  inline void
  parse(ParameterHandler &prm, const std::string &prm_text)
  {
    Spheroid::declare_all_parameters(prm);
    prm.parse_input_from_string(prm_text);
  }

  /// Runs the scene and returns its statistics.csv.
  inline Spheroid::IO::StatisticsData
  run_scene(const std::string &prm_text)
  {
    ParameterHandler prm;
    parse(prm, prm_text);
    if (prm.get_integer("Dimension") == 2)
      Spheroid::Simulator<2>(prm, MPI_COMM_WORLD).run();
    else
      Spheroid::Simulator<3>(prm, MPI_COMM_WORLD).run();
    return Spheroid::IO::read_statistics(prm.get("Output directory") +
                                         "/statistics.csv");
  }

  /// Largest |a_i - b_i| over the rows, divided by @p scale.
  inline double
  max_difference(const std::vector<double> &a,
                 const std::vector<double> &b,
                 const double               scale)
  {
    AssertDimension(a.size(), b.size());
    double difference = 0;
    for (unsigned int i = 0; i < a.size(); ++i)
      difference = std::max(difference, std::abs(a[i] - b[i]));
    return difference / scale;
  }

  /// Values of the curve (@p times, @p values) at @p at, linearly
  /// interpolated (two runs' rows differ where one cut a step).
  inline std::vector<double>
  interpolate(const std::vector<double> &times,
              const std::vector<double> &values,
              const std::vector<double> &at)
  {
    std::vector<double> result;
    for (const double t : at)
      {
        const auto upper = std::lower_bound(times.begin(), times.end(), t);
        if (upper == times.begin() || upper == times.end())
          {
            result.push_back(upper == times.end() ? values.back() :
                                                    values.front());
            continue;
          }
        const unsigned int i = upper - times.begin();
        const double       w = (t - times[i - 1]) / (times[i] - times[i - 1]);
        result.push_back((1 - w) * values[i - 1] + w * values[i]);
      }
    return result;
  }

  /// Prints "<what> below <bound>: yes|no" to deallog, and the value to the
  /// screen (not compared), so a failure shows by how much.
  inline void
  check_below(const std::string &what, const double value, const double bound)
  {
    std::cout << "  " << what << " = " << value << " (bound " << bound << ")"
              << std::endl;
    deallog << what << " below " << bound << ": "
            << (value < bound ? "yes" : "no") << std::endl;
  }

  /// A run of a homogeneous compression scene and the exact solution of
  /// Verification::HomogeneousCompression (of the solid's or the fluid's
  /// law, as the scene's Model says) at its rows.
  struct HomogeneousComparison
  {
    Spheroid::IO::StatisticsData statistics;
    std::vector<double>          exact_force, exact_height;
    double                       initial_height;
  };

  inline HomogeneousComparison
  run_homogeneous(const std::string &prm_text,
                  const bool         plane_strain,
                  const double       cross_section)
  {
    HomogeneousComparison result{run_scene(prm_text), {}, {}, 0};

    ParameterHandler prm;
    parse(prm, prm_text);
    Spheroid::MaterialParameters material;
    material.parse_parameters(prm);
    Spheroid::Loading::LoadingSchedule schedule;
    schedule.parse_parameters(prm);
    prm.enter_subsection("Geometry");
    result.initial_height = prm.get_double("Height");
    prm.leave_subsection();

    const std::vector<double> &times = result.statistics.column("time");
    using Spheroid::Verification::HomogeneousCompression;
    const auto exact =
      (prm.get("Model") == "fluid" ?
         HomogeneousCompression::for_fluid(material,
                                           schedule,
                                           plane_strain,
                                           result.initial_height,
                                           cross_section) :
         HomogeneousCompression(material,
                                schedule,
                                plane_strain,
                                result.initial_height,
                                cross_section))
        .solve(times);
    for (const auto &state : exact)
      {
        result.exact_force.push_back(state.force);
        result.exact_height.push_back(state.height);
      }
    // On the screen (not compared): the two curves every 12 s, or every row
    // with the environment variable SPHEROID_ALL_ROWS set (for studies).
    for (unsigned int i = 0; i < times.size();
         i += (std::getenv("SPHEROID_ALL_ROWS") ? 1 : 24))
      std::cout << "  t = " << times[i] << ": force "
                << result.statistics.column("force")[i] << " exact "
                << result.exact_force[i] << ", height "
                << result.statistics.column("height")[i] << " exact "
                << result.exact_height[i] << std::endl;
    return result;
  }

  /// Largest |volume_change| of a run, checked against @p bound under the
  /// name @p what (an area in plane strain).
  inline void
  check_volume_kept(const Spheroid::IO::StatisticsData &statistics,
                    const double                        bound,
                    const std::string &what = "max |volume change|")
  {
    const std::vector<double> &change = statistics.column("volume_change");
    check_below(what,
                max_difference(change,
                               std::vector<double>(change.size(), 0.),
                               1.),
                bound);
  }

  /// The fluid's two measures of the plate force, the paper's eq. 21 on the
  /// mid-plane section (column section_force) and the plates' reaction
  /// (column force): their largest difference over the largest force.
  inline void
  check_section_force(const Spheroid::IO::StatisticsData &statistics,
                      const double                        bound)
  {
    const std::vector<double> &force = statistics.column("force");
    check_below("max |section force - force| / largest force",
                max_difference(statistics.column("section_force"),
                               force,
                               *std::max_element(force.begin(), force.end())),
                bound);
  }

  /// Compares a homogeneous compression run with the exact solution: force
  /// error relative to the peak force, height error relative to the initial
  /// height, volume change.  Returns the run's statistics.
  inline Spheroid::IO::StatisticsData
  check_homogeneous_run(const std::string &prm_text,
                        const bool         plane_strain,
                        const double       cross_section,
                        const double       force_bound,
                        const double       height_bound)
  {
    const HomogeneousComparison run =
      run_homogeneous(prm_text, plane_strain, cross_section);
    const Spheroid::IO::StatisticsData &statistics = run.statistics;
    const double                        peak =
      *std::max_element(run.exact_force.begin(), run.exact_force.end());
    deallog << "rows: " << statistics.column("time").size()
            << ", exact peak force " << std::setprecision(4) << peak
            << std::endl;
    check_below("max force error / peak force",
                max_difference(statistics.column("force"),
                               run.exact_force,
                               peak),
                force_bound);
    check_below("max height error / initial height",
                max_difference(statistics.column("height"),
                               run.exact_height,
                               run.initial_height),
                height_bound);
    check_volume_kept(statistics, 1e-3);
    return statistics;
  }
} // namespace Testing

#endif
