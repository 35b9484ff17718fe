#include <deal.II/base/config.h>

#include <spheroid/core/version.h>

#include <spheroid_version_info.h>

namespace Spheroid
{
  std::string
  program_version()
  {
    return SPHEROID_VERSION;
  }



  std::string
  build_commit()
  {
    return std::string(SPHEROID_GIT_COMMIT) + SPHEROID_GIT_STATE;
  }



  std::string
  version_line()
  {
    return "spheroid " + program_version() + ", commit " + build_commit() +
           ", deal.II " + DEAL_II_PACKAGE_VERSION;
  }
} // namespace Spheroid
