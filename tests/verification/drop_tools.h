// Measures of a relaxing drop's shape, shared by the drop tests.
#ifndef spheroid_tests_drop_tools_h
#define spheroid_tests_drop_tools_h

#include <spheroid/io/statistics_table.h>

#include <cmath>
#include <vector>

namespace Testing
{
  /// A drop's deformation D = (H - W) / (H + W) at each row (columns
  /// height and width).
  inline std::vector<double>
  drop_deformation(const Spheroid::IO::StatisticsData &statistics)
  {
    const std::vector<double> &H = statistics.column("height");
    const std::vector<double> &W = statistics.column("width");
    std::vector<double>        D;
    for (unsigned int i = 0; i < H.size(); ++i)
      D.push_back((H[i] - W[i]) / (H[i] + W[i]));
    return D;
  }

  /// The decay rate of a drop's deformation [1/s]: minus the least-squares
  /// slope of ln D over the rows after the first.
  inline double
  deformation_decay_rate(const Spheroid::IO::StatisticsData &statistics)
  {
    const std::vector<double> &t  = statistics.column("time");
    const std::vector<double>  D  = drop_deformation(statistics);
    double                     st = 0, sy = 0, stt = 0, sty = 0;
    unsigned int               n = 0;
    for (unsigned int i = 1; i < t.size(); ++i)
      {
        const double y = std::log(D[i]);
        st += t[i];
        sy += y;
        stt += t[i] * t[i];
        sty += t[i] * y;
        ++n;
      }
    return -(n * sty - st * sy) / (n * stt - st * st);
  }
} // namespace Testing

#endif
