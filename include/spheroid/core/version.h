#ifndef spheroid_core_version_h
#define spheroid_core_version_h

#include <string>

namespace Spheroid
{
  /// The program's version, e.g. "0.1.0".
  std::string
  program_version();

  /// The git commit the program was built from ("unknown" outside a git
  /// checkout), followed by " (with uncommitted changes)" where the tracked
  /// files differed from it.
  std::string
  build_commit();

  /// One line for the top of the screen output, log.txt and reports:
  /// program version, commit and the deal.II version it is built on.
  std::string
  version_line();
} // namespace Spheroid

#endif
