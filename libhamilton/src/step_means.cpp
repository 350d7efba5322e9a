#include "hamilton/step_means.hpp"

#include <cmath>

namespace hamilton {

double extrapolation_weight(const StepMeans& before, double t1, double t, double max_reach) {
  if (!before.valid) return 0.0;
  const double spacing = t1 - before.midpoint;
  const double reach = t - t1;
  // A step and its reverse share their midpoint (to round-off of t).
  if (!(std::abs(spacing) > 1e-9 * (std::abs(reach) + std::abs(t1))) ||
      std::abs(reach) > max_reach * std::abs(spacing))
    return 0.0;
  return reach / spacing;
}

}  // namespace hamilton
