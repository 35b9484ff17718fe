#ifndef spheroid_fit_measured_curve_h
#define spheroid_fit_measured_curve_h

#include <string>
#include <vector>

namespace Spheroid
{
  namespace Fit
  {
    /// The kinds of file Fit/Measured data reads, told apart by the header.
    enum class DataFormat
    {
      /// The program's own statistics.csv columns: time [s], force [N],
      /// height [m] (optional); the plates follow subsection Loading.
      statistics,
      /// A CellScale Microsquisher export: Time (ms), Force (uN), Tip
      /// Displacement (um), Base Displacement (um), Current Size (um); the
      /// upper plate follows the measured tip travel.
      microsquisher
    };

    /// A measured compression curve in SI units.
    struct MeasuredCurve
    {
      std::string filename;
      DataFormat  format = DataFormat::statistics;
      /// [s], increasing; a Microsquisher curve starts at 0 (its first row).
      std::vector<double> time;
      /// Force on the upper plate, positive in compression [N].
      std::vector<double> force;
      /// Sample height [m]; empty if the file has none.
      std::vector<double> height;
      /// Approach of the upper plate since the first row [m]
      /// (Microsquisher only: the tip travel).
      std::vector<double> plate_travel;

      bool
      has_height() const
      {
        return !height.empty();
      }
    };

    /// The fewest rows a fit accepts.
    constexpr unsigned int minimal_number_of_rows = 10;

    /**
     * Reads @p filename.  The first line that names the columns decides the
     * format (lines before it, such as an export's preamble, are skipped);
     * other columns are ignored.  Throws with a message that names the file
     * and, where it applies, the line: a missing file or column, a value
     * that is not a finite number, a time that does not increase, fewer
     * than minimal_number_of_rows rows.
     */
    MeasuredCurve
    read_measured_curve(const std::string &filename);
  } // namespace Fit
} // namespace Spheroid

#endif
