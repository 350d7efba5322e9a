#pragma once
// What a composed or adaptive step builds on: a one-step scheme that steps
// by any h (negative and unequal sub-steps included: the endpoint step is
// symmetric, docs/theory.md) and whose stepping state can be saved and
// restored, so that a failed or rejected step can be undone. The augmented
// endpoint step (HamiltonScheme) and the reduced one (ReducedScheme) are
// both; a composition of either is one too.

#include "hamilton/energy_account.hpp"
#include "hamilton/increment_history.hpp"
#include "hamilton/scheme.hpp"
#include "hamilton/step_means.hpp"

namespace hamilton {

/// What advance() changes in an endpoint step (same sizes after the first
/// save: no allocation).
struct StepCheckpoint {
  State state;
  Vector accel;              ///< the last step's (v2 - v1)/h, for the predictor
  double midpoint = 0.0;     ///< s, the last step's midpoint (HamiltonScheme)
  StepMeans before;          ///< the step before the last one (HamiltonScheme's predictor)
  IncrementHistory history;  ///< the last steps' increments, for the predictor (ReducedScheme)
  /// Multipliers the step carries beyond State::lambda: the unilateral rows'
  /// (HamiltonScheme), the eliminated rows' estimate (ReducedScheme).
  Vector carried;
  EnergyAccount account;  ///< the work booked so far
  long steps = 0;
};

/// A Scheme whose advance(h) accepts any h != 0 and which can be rewound.
class EndpointStep : public Scheme {
 public:
  virtual void save(StepCheckpoint& c) const = 0;     ///< copies the stepping state into c
  virtual void restore(const StepCheckpoint& c) = 0;  ///< returns to a state saved by save()
  /// Sets the state's time (a composed step ends at t + h exactly, not at
  /// the round-off of its sub-steps' sum).
  virtual void set_time(double t) = 0;
  /// The next advance() is sub-step `stage` of `stages` of a composed step
  /// (composed_scheme.hpp), or a step of its own (stage -1): a step whose
  /// predictor learns from the same sub-step of the last composed steps
  /// (stage_corrections.hpp) keys it by this.
  virtual void set_stage(int stage, int stages) {
    (void)stage;
    (void)stages;
  }
};

}  // namespace hamilton
