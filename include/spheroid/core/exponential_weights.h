#ifndef spheroid_core_exponential_weights_h
#define spheroid_core_exponential_weights_h

namespace Spheroid
{
  /**
   * Weights of the exact integral of dY/dt = (g(t) - Y)/tau over a step of
   * length dt when g varies linearly in time over the step:
   * Y_new = decay Y_old + weight_old g_old + weight_new g_new.
   * Stable and exact for any dt/tau.  The solid uses it for its internal
   * tensors H_i (g = C^-1), the fluid for its Maxwell tensor in the frame
   * convected over the step; see doc/solid-model.md and doc/fluid-model.md.
   */
  struct ExponentialWeights
  {
    double decay;
    double weight_old;
    double weight_new;
  };

  ExponentialWeights
  exponential_weights(const double dt, const double relaxation_time);
} // namespace Spheroid

#endif
