#include <spheroid/core/blas_threads.h>

#include <dlfcn.h>

#include <cstdlib>

namespace Spheroid
{
  void
  use_one_blas_thread()
  {
    if (std::getenv("OPENBLAS_NUM_THREADS") != nullptr)
      return;
    using SetThreads = void (*)(int);
    if (const auto set_threads = reinterpret_cast<SetThreads>(
          dlsym(RTLD_DEFAULT, "openblas_set_num_threads")))
      set_threads(1);
  }
} // namespace Spheroid
