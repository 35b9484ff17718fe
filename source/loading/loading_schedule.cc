#include <spheroid/loading/loading_schedule.h>

#include <algorithm>
#include <cmath>

namespace Spheroid
{
  namespace Loading
  {
    void
    LoadingSchedule::declare_parameters(dealii::ParameterHandler &prm)
    {
      using dealii::Patterns::Double;
      using dealii::Patterns::Selection;
      prm.enter_subsection("Loading");
      prm.declare_entry("Plate speed",
                        "3e-6",
                        Double(0),
                        "Approach speed of the upper plate towards the lower "
                        "one during compression (and its retraction speed "
                        "during a slow release) [m/s].");
      prm.declare_entry("Compression time",
                        "36",
                        Double(0),
                        "Duration of the compression phase [s].");
      prm.declare_entry("Hold time",
                        "60",
                        Double(0),
                        "Duration of the hold phase, plate at rest [s].");
      prm.declare_entry("Release",
                        "slow",
                        Selection("slow|instantaneous|none"),
                        "What happens after the hold: slow = the upper plate "
                        "moves back at the plate speed; instantaneous = both "
                        "plates vanish at the end of the hold; none = the "
                        "plate stays.");
      prm.declare_entry("End time", "132", Double(0), "End of the run [s].");
      prm.leave_subsection();
    }



    void
    LoadingSchedule::parse_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Loading");
      plate_speed                 = prm.get_double("Plate speed");
      compression_time            = prm.get_double("Compression time");
      hold_time                   = prm.get_double("Hold time");
      const std::string release_s = prm.get("Release");
      release                     = (release_s == "slow" ?
                                       Release::slow :
                                       (release_s == "instantaneous" ? Release::instantaneous :
                                                                       Release::none));
      end_time                    = prm.get_double("End time");
      prm.leave_subsection();

      AssertThrow(end_time > 0,
                  dealii::ExcMessage(
                    "Loading/End time must be positive; it is " +
                    std::to_string(end_time) + "."));
    }



    Phase
    LoadingSchedule::phase(const double t) const
    {
      if (t <= compression_time)
        return Phase::compression;
      if (t <= end_of_hold())
        return Phase::hold;
      return Phase::release;
    }



    std::string
    LoadingSchedule::phase_name(const Phase phase)
    {
      switch (phase)
        {
          case Phase::compression:
            return "compression";
          case Phase::hold:
            return "hold";
          default:
            return "release";
        }
    }



    void
    LoadingSchedule::follow_measured_travel(const std::vector<double> &times,
                                            const std::vector<double> &approach)
    {
      AssertThrow(times.size() >= 2 && times.size() == approach.size() &&
                    times.front() == 0,
                  dealii::ExcInternalError());
      travel_times         = times;
      travel_approach      = approach;
      const auto   peak    = std::max_element(approach.begin(), approach.end());
      const double largest = *peak;
      std::size_t  last_held = peak - approach.begin();
      for (std::size_t i = last_held; i < approach.size(); ++i)
        if (approach[i] >= 0.995 * largest)
          last_held = i;
      compression_time = times[peak - approach.begin()];
      hold_time        = times[last_held] - compression_time;
      end_time         = times.back();
      release          = Release::slow;
      plate_speed = (compression_time > 0 ? largest / compression_time : 0);
    }



    double
    LoadingSchedule::plate_approach(const double t) const
    {
      const double t_clamped = std::max(t, 0.);
      if (!travel_times.empty())
        {
          if (t_clamped >= travel_times.back())
            return travel_approach.back();
          const std::size_t i = std::upper_bound(travel_times.begin(),
                                                 travel_times.end(),
                                                 t_clamped) -
                                travel_times.begin();
          const double w = (t_clamped - travel_times[i - 1]) /
                           (travel_times[i] - travel_times[i - 1]);
          return (1 - w) * travel_approach[i - 1] + w * travel_approach[i];
        }
      const double maximum = plate_speed * compression_time;
      switch (phase(t_clamped))
        {
          case Phase::compression:
            return plate_speed * t_clamped;
          case Phase::hold:
            return maximum;
          default:
            if (release == Release::slow)
              return maximum - plate_speed * (t_clamped - end_of_hold());
            return maximum;
        }
    }



    double
    LoadingSchedule::approach_rate(const double t) const
    {
      if (!travel_times.empty())
        {
          if (t <= 0 || t > travel_times.back())
            return 0;
          // The segment that ends at or after t (left limit at a sample).
          const std::size_t i =
            std::lower_bound(travel_times.begin(), travel_times.end(), t) -
            travel_times.begin();
          return (travel_approach[i] - travel_approach[i - 1]) /
                 (travel_times[i] - travel_times[i - 1]);
        }
      switch (phase(t))
        {
          case Phase::compression:
            return (t > 0 ? plate_speed : 0.);
          case Phase::hold:
            return 0;
          default:
            return (release == Release::slow ? -plate_speed : 0.);
        }
    }



    bool
    LoadingSchedule::plates_present(const double t) const
    {
      return !(release == Release::instantaneous && t > end_of_hold());
    }



    std::vector<double>
    LoadingSchedule::phase_boundaries() const
    {
      std::vector<double> boundaries;
      for (const double b : {compression_time, end_of_hold()})
        if (b > 0 && b < end_time)
          boundaries.push_back(b);
      return boundaries;
    }



    double
    LoadingSchedule::next_step_end(const double t, const double max_step) const
    {
      Assert(max_step > 0, dealii::ExcInternalError());
      // Relative tolerance under which two times count as the same, so that
      // round-off never produces a step of 1e-14 s.
      const double same_time = 1e-10 * std::max(1., end_time);

      std::vector<double> targets = phase_boundaries();
      targets.push_back(end_time);
      for (const double target : targets)
        if (target > t + same_time)
          {
            const double remaining = target - t;
            if (remaining <= max_step * (1 + 1e-10))
              return target;
            // Split what is left before the boundary into equal steps rather
            // than leaving a sliver as the last one.
            // (The margin is relative: round-off in t grows with the number
            // of steps taken.)
            const double n_steps =
              std::ceil(remaining / max_step * (1 - 1e-10));
            return t + remaining / n_steps;
          }
      return end_time;
    }
  } // namespace Loading
} // namespace Spheroid
