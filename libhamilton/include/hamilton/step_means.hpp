#pragma once
// What the augmented endpoint step's predictor extrapolates: a step's mean
// acceleration (v2 - v1)/h and its multipliers, which the symmetric step
// makes their values at the step's midpoint to O(h^2). The predictor
// extrapolates the last two steps' means linearly in time to the next
// step's midpoint. A composed step's sub-steps are unequal and some run
// backward, so the last midpoint lies up to about a sub-step from the next
// one; the last step's mean alone (the predictor before) is off by the
// rate of change times that distance (docs/accuracy-cost.md, measured).

#include "hamilton/types.hpp"

namespace hamilton {

/// One step's means and the time they belong to.
struct StepMeans {
  Vector accel;           ///< (v2 - v1)/h; at the start, the index-1 acceleration
  Vector lambda;          ///< the multipliers of the step (at the start: index-1)
  double midpoint = 0.0;  ///< s
  bool valid = false;     ///< false until a step (or the start) has filled it
};

/// The weight w of the linear extrapolation from `before` (midpoint t0) and
/// the last step's means (midpoint t1) to time t: value(t) ~ (1 + w) last -
/// w before. 0 (the last means alone) where `before` is not valid, where the
/// two midpoints (nearly) coincide, as a step and its reverse leave them, or
/// where t lies farther beyond t1 than `max_reach` times their distance.
double extrapolation_weight(const StepMeans& before, double t1, double t, double max_reach = 8.0);

}  // namespace hamilton
