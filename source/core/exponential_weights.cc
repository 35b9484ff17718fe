#include <spheroid/core/exponential_weights.h>

#include <cmath>

namespace Spheroid
{
  ExponentialWeights
  exponential_weights(const double dt, const double relaxation_time)
  {
    const double       h = dt / relaxation_time;
    ExponentialWeights w;
    w.decay = std::exp(-h);
    // weight_old = (1 - e^-h (1 + h)) / h; for small h the difference
    // cancels, so use its series there.
    if (h < 1e-3)
      w.weight_old = h / 2 - h * h / 3 + h * h * h / 8 - h * h * h * h / 30;
    else
      w.weight_old = (-std::expm1(-h) - h * w.decay) / h;
    w.weight_new = -std::expm1(-h) - w.weight_old;
    return w;
  }
} // namespace Spheroid
