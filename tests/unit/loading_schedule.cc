// Checks Spheroid::Loading::LoadingSchedule (plate speed v = 3e-6 m/s,
// compression up to t_c = 36 s, hold up to t_h = 96 s, end 132 s) against the
// protocol written out by hand in this file:
//  - plate_approach(t) against d(t) = v t (compression), v t_c (hold) and
//    v t_c - v (t - t_h) (slow release) resp. v t_c (instantaneous, none);
//  - approach_rate(t) against the piecewise rate and against a backward
//    difference of plate_approach (the rate is documented as a left limit);
//  - plates_present() and phase() on both sides of the phase boundaries;
//  - time stepping with next_step_end from 0 with max steps 0.5 and 0.7
//    (0.7 does not divide the phase lengths): the steps land exactly on 36,
//    96 and 132, never exceed the max step, are equal within a phase, and
//    their number is sum_phases ceil(length / max_step);
//  - declare_parameters/parse_parameters through a ParameterHandler.

#include <deal.II/base/logstream.h>
#include <deal.II/base/parameter_handler.h>

#include <spheroid/loading/loading_schedule.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <vector>

#include "check_tools.h"

using namespace dealii;
using UnitTest::check;
using UnitTest::rounded;
using namespace Spheroid::Loading;

namespace
{
  const double v   = 3e-6;
  const double t_c = 36;
  const double t_h = 96; // end of the hold


  std::string
  scientific(const double x)
  {
    std::ostringstream s;
    s << std::scientific << std::setprecision(3) << x;
    return s.str();
  }


  std::string
  release_name(const Release release)
  {
    return release == Release::slow ?
             "slow" :
             (release == Release::instantaneous ? "instantaneous" : "none");
  }

  LoadingSchedule
  make_schedule(const Release release)
  {
    LoadingSchedule schedule;
    schedule.plate_speed      = v;
    schedule.compression_time = t_c;
    schedule.hold_time        = 60;
    schedule.end_time         = 132;
    schedule.release          = release;
    return schedule;
  }

  double
  reference_approach(const Release release, const double t)
  {
    if (t <= 0)
      return 0;
    if (t <= t_c)
      return v * t;
    if (t <= t_h || release != Release::slow)
      return v * t_c;
    return v * t_c - v * (t - t_h);
  }

  double
  reference_rate(const Release release, const double t)
  {
    if (t <= 0)
      return 0;
    if (t <= t_c)
      return v;
    if (t <= t_h)
      return 0;
    return release == Release::slow ? -v : 0.;
  }



  void
  test_approach(const Release release)
  {
    deallog << "release " << release_name(release) << std::endl;
    const LoadingSchedule schedule = make_schedule(release);

    double approach_error = 0, rate_error = 0, difference_error = 0;
    for (const double t : {0., 18., 36., 60., 96., 114., 132.})
      {
        const double d = schedule.plate_approach(t);
        approach_error = std::max(approach_error,
                                  std::abs(d - reference_approach(release, t)));
        rate_error     = std::max(rate_error,
                              std::abs(schedule.approach_rate(t) -
                                       reference_rate(release, t)));
        // Backward difference: the step ending at t.
        if (t > 0)
          {
            const double dt = 1e-3;
            difference_error =
              std::max(difference_error,
                       std::abs((d - schedule.plate_approach(t - dt)) / dt -
                                schedule.approach_rate(t)));
          }
        deallog << "  t = " << rounded(t) << ": approach [um] "
                << rounded(1e6 * d) << ", rate [um/s] "
                << rounded(1e6 * schedule.approach_rate(t)) << std::endl;
      }
    check("  approach matches the protocol (abs. error < 1e-16 m)",
          approach_error < 1e-16,
          "error " + scientific(approach_error));
    check("  rate matches the protocol (abs. error < 1e-18 m/s)",
          rate_error < 1e-18,
          "error " + scientific(rate_error));
    check("  rate matches backward differences (abs. error < 1e-14 m/s)",
          difference_error < 1e-14,
          "error " + scientific(difference_error));
    check("  no approach before t = 0",
          schedule.plate_approach(-1.) == 0 &&
            schedule.approach_rate(-1.) == 0);

    const bool vanish = (release == Release::instantaneous);
    check("  plates present up to t = 96 and " +
            std::string(vanish ? "gone" : "present") + " after it",
          schedule.plates_present(0) && schedule.plates_present(95.9) &&
            schedule.plates_present(96) &&
            schedule.plates_present(96.1) == !vanish &&
            schedule.plates_present(132) == !vanish);
  }



  void
  test_phases()
  {
    const LoadingSchedule schedule = make_schedule(Release::slow);
    const std::vector<std::pair<double, Phase>> expected = {
      {0., Phase::compression},
      {36., Phase::compression},
      {36.1, Phase::hold},
      {96., Phase::hold},
      {96.1, Phase::release},
      {132., Phase::release}};
    bool ok = true;
    for (const auto &[t, phase] : expected)
      {
        ok = ok && (schedule.phase(t) == phase);
        deallog << "phase at t = " << rounded(t) << ": "
                << LoadingSchedule::phase_name(schedule.phase(t)) << std::endl;
      }
    check("phase boundaries belong to the phase that ends there", ok);
    const std::vector<double> boundaries = schedule.phase_boundaries();
    check("phase_boundaries() = {36, 96}",
          boundaries == std::vector<double>{36., 96.});
  }



  void
  test_stepping(const double max_step)
  {
    deallog << "stepping with max step " << rounded(max_step) << std::endl;
    const LoadingSchedule schedule = make_schedule(Release::slow);

    // The steps of each phase, in order.
    std::vector<std::vector<double>> steps(3);
    std::vector<double>              times;
    double                           t = 0;
    while (t < schedule.end_time && times.size() < 10000)
      {
        const double t_new = schedule.next_step_end(t, max_step);
        steps[t_new <= t_c ? 0 : (t_new <= t_h ? 1 : 2)].push_back(t_new - t);
        times.push_back(t_new);
        t = t_new;
      }

    bool lands = true;
    for (const double target : {36., 96., 132.})
      lands =
        lands && (std::find(times.begin(), times.end(), target) != times.end());
    check("  lands exactly on 36, 96 and 132", lands && times.back() == 132);

    double       min_step = max_step, max_taken = 0;
    bool         uniform = true;
    unsigned int n_steps = 0;
    for (const std::vector<double> &phase_steps : steps)
      for (const double step : phase_steps)
        {
          min_step  = std::min(min_step, step);
          max_taken = std::max(max_taken, step);
          uniform   = uniform && std::abs(step - phase_steps[0]) < 1e-12 * step;
          ++n_steps;
        }
    check("  no step exceeds the max step (rel. 1e-12)",
          max_taken <= max_step * (1 + 1e-12),
          "largest step " + scientific(max_taken));
    check("  steps are equal within each phase", uniform);

    const unsigned int expected_steps = static_cast<unsigned int>(
      std::ceil(36 / max_step - 1e-12) + std::ceil(60 / max_step - 1e-12) +
      std::ceil(36 / max_step - 1e-12));
    check("  number of steps = sum of ceil(phase length / max step)",
          n_steps == expected_steps,
          "expected " + std::to_string(expected_steps));
    deallog << "  steps: " << n_steps << " (" << steps[0].size() << " + "
            << steps[1].size() << " + " << steps[2].size() << "), smallest "
            << rounded(min_step) << ", largest " << rounded(max_taken)
            << std::endl;
    check("  next_step_end at the end time stays there",
          schedule.next_step_end(132, max_step) == 132);
  }



  void
  test_parameters()
  {
    {
      // Defaults of the parameter file equal those of the class.
      ParameterHandler prm;
      LoadingSchedule::declare_parameters(prm);
      prm.parse_input_from_string("");
      LoadingSchedule       schedule;
      const LoadingSchedule defaults;
      schedule.plate_speed = schedule.compression_time = schedule.hold_time =
        schedule.end_time                              = -1;
      schedule.release                                 = Release::none;
      schedule.parse_parameters(prm);
      check("default parameters equal the class defaults",
            schedule.plate_speed == defaults.plate_speed &&
              schedule.compression_time == defaults.compression_time &&
              schedule.hold_time == defaults.hold_time &&
              schedule.end_time == defaults.end_time &&
              schedule.release == defaults.release);
    }
    for (const std::string release : {"instantaneous", "none", "slow"})
      {
        ParameterHandler prm;
        LoadingSchedule::declare_parameters(prm);
        prm.parse_input_from_string("subsection Loading\n"
                                    "  set Plate speed      = 2.5e-6\n"
                                    "  set Compression time = 30\n"
                                    "  set Hold time        = 45\n"
                                    "  set Release          = " +
                                    release +
                                    "\n"
                                    "  set End time         = 100\n"
                                    "end\n");
        LoadingSchedule schedule;
        schedule.parse_parameters(prm);
        const Release expected =
          (release == "slow" ?
             Release::slow :
             (release == "none" ? Release::none : Release::instantaneous));
        check("parameters read (release " + release + ")",
              schedule.plate_speed == 2.5e-6 &&
                schedule.compression_time == 30 && schedule.hold_time == 45 &&
                schedule.end_time == 100 && schedule.release == expected &&
                schedule.phase_boundaries() == std::vector<double>{30., 75.});
        deallog << "  approach at t = 90: "
                << rounded(1e6 * schedule.plate_approach(90)) << " um"
                << std::endl;
      }
  }
} // namespace



int
main()
{
  std::ofstream logfile("output");
  deallog.attach(logfile, /*print_job_id=*/false);
  deallog.depth_console(0);

  for (const Release release :
       {Release::slow, Release::instantaneous, Release::none})
    test_approach(release);
  test_phases();
  test_stepping(0.5);
  test_stepping(0.7);
  test_parameters();
}
