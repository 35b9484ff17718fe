// Printing helpers shared by the unit tests: every check prints one line
// ending in "yes" or "no" into deallog, so that a failure changes the output.
#ifndef spheroid_tests_unit_check_tools_h
#define spheroid_tests_unit_check_tools_h

#include <deal.II/base/logstream.h>

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

namespace UnitTest
{
  /// @p x with 6 significant digits; round-off-sized values print as 0.
  inline std::string
  rounded(const double x)
  {
    std::ostringstream s;
    s << std::setprecision(6) << (std::abs(x) < 1e-12 ? 0. : x);
    return s.str();
  }

  /// "<what> (error < tolerance): yes", or "no, error <error>".
  inline void
  check(const std::string &what, const double error, const double tolerance)
  {
    std::ostringstream s;
    s << what << " (error < " << tolerance << "): ";
    if (error < tolerance)
      s << "yes";
    else
      s << "no, error " << error;
    dealii::deallog << s.str() << std::endl;
  }

  /// "<what>: yes", or "no[, detail]".
  inline void
  check(const std::string &what, const bool ok, const std::string &detail = "")
  {
    dealii::deallog << what << ": "
                    << (ok ? "yes" : (detail.empty() ? "no" : "no, " + detail))
                    << std::endl;
  }
} // namespace UnitTest

#endif
