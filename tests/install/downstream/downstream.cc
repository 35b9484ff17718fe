// Links the installed library and prints its version line.
#include <spheroid/core/version.h>

#include <iostream>

int
main()
{
  std::cout << Spheroid::version_line() << std::endl;
  return 0;
}
