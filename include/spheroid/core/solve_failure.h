#ifndef spheroid_core_solve_failure_h
#define spheroid_core_solve_failure_h

#include <stdexcept>
#include <string>

namespace Spheroid
{
  /**
   * A linear or nonlinear solve of a time step failed in a way that a shorter
   * step may cure (a singular or indefinite system, a Krylov solver that does
   * not converge).  The time loop cuts the step on this exception only; every
   * other exception is an error of the input or the set-up and ends the run
   * with its message.
   */
  class SolveFailure : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };
} // namespace Spheroid

#endif
