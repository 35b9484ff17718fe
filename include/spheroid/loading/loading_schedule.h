#ifndef spheroid_loading_loading_schedule_h
#define spheroid_loading_loading_schedule_h

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace Spheroid
{
  namespace Loading
  {
    /// What happens to the plates after the hold.
    enum class Release
    {
      slow,          ///< the upper plate moves back at the plate speed
      instantaneous, ///< both plates vanish at the end of the hold
      none           ///< the upper plate stays where it is
    };

    /// The phase a time belongs to; a phase boundary belongs to the phase
    /// that ends there.
    enum class Phase
    {
      compression,
      hold,
      release
    };

    /**
     * The plate protocol of a parallel-plate compression test as a function
     * of time: compress at constant speed, hold, release.
     *
     * The schedule speaks of the approach d(t) >= 0 of the upper plate
     * towards the lower one [m]; where the plates sit in space is decided
     * by the geometry (see Contact::PlatePair).  It also chooses the time
     * steps so that they land on the phase boundaries.
     */
    class LoadingSchedule
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);

      /// Approach of the upper plate at time @p t [m]; negative once a slow
      /// release has taken the plate beyond its starting position.
      double
      plate_approach(const double t) const;

      /// d(plate_approach)/dt at time @p t [m/s] (left limit at a phase
      /// boundary, so that it describes the step ending at @p t).
      double
      approach_rate(const double t) const;

      /// False once an instantaneous release has taken the plates away.
      bool
      plates_present(const double t) const;

      Phase
      phase(const double t) const;

      static std::string
      phase_name(const Phase phase);

      /// End of the step that starts at @p t with at most @p max_step:
      /// never beyond the next phase boundary or the end time, and never a
      /// sliver much smaller than the step before a boundary.
      double
      next_step_end(const double t, const double max_step) const;

      /// The end of the compression and the end of the hold.
      std::vector<double>
      phase_boundaries() const;

      /**
       * Drives the upper plate by a measured travel instead of the constant
       * speed: the approach @p approach [m] at the increasing @p times [s]
       * (from 0), linear in between.  The compression ends where the
       * approach is largest, the hold where the plate starts back for good
       * (the last time within 0.5 % of the largest approach), the run at
       * the last time; Plate speed becomes the mean speed of the
       * compression.
       */
      void
      follow_measured_travel(const std::vector<double> &times,
                             const std::vector<double> &approach);

      double  plate_speed      = 3e-6;
      double  compression_time = 36;
      double  hold_time        = 60;
      Release release          = Release::slow;
      double  end_time         = 132;

    private:
      double
      end_of_hold() const
      {
        return compression_time + hold_time;
      }

      /// The measured travel (follow_measured_travel); empty: constant
      /// speed.
      std::vector<double> travel_times, travel_approach;
    };
  } // namespace Loading
} // namespace Spheroid

#endif
