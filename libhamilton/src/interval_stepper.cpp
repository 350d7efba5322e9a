#include "hamilton/interval_stepper.hpp"

#include <algorithm>
#include <cmath>

#include "hamilton/logging.hpp"
#include "hamilton/step_failure.hpp"

namespace hamilton {

namespace {

Failure make_failure(const StepReport& r, double t, long step) {
  Failure f{t, step, r.status, describe_failure(r, t, step), {}, {}, 0.0};
  f.component = r.worst.component;
  f.equation = r.worst.equation;
  f.residual = r.worst_residual;
  return f;
}

// A SUNDIALS failure comes from its own step control: halving the output
// interval would not change it, nor would it keep a scheme that cannot hold
// a contact from reaching it. Newton failures of a fixed step do depend on
// the step size, and leave the scheme's state as it was.
bool retryable(StepStatus s) {
  return s != StepStatus::SolverError && s != StepStatus::ContactReached && s != StepStatus::Ok;
}

}  // namespace

IntervalStepper::IntervalStepper(Scheme& scheme, double dt, const StepReduction& reduction)
    : scheme_(scheme), dt_(dt), reduction_(reduction) {
  tally_.smallest_step = std::abs(dt);
  last_start_ = scheme.state().q;
  attempt_start_ = last_start_;
}

std::optional<Failure> IntervalStepper::advance(double length, long interval) {
  using clock = std::chrono::steady_clock;
  last_iterations_ = 0;
  double remaining = length;
  for (;;) {
    // Sizes are magnitudes with the interval's sign (backward steps).
    const double reduced = std::copysign(std::ldexp(std::abs(dt_), -level_), remaining);
    double h = level_ == 0 || std::abs(reduced) >= std::abs(remaining) ? remaining : reduced;
    if (same_step_size(remaining, h)) h = remaining;  // land on the end
    const double t_sub = scheme_.state().t;
    attempt_start_ = scheme_.state().q;  // same size after the first: no allocation
    const auto t0 = clock::now();
    // A step that reports Ok but leaves a non-finite state has moved the
    // scheme: it is a failure, but not one to retry from.
    const StepReport raw = scheme_.advance(h);
    const StepReport r = check_finite(raw, scheme_.state());
    tally_.in_scheme += clock::now() - t0;
    tally_.newton_iterations_total += r.newton_iterations;
    tally_.newton_iterations_max = std::max(tally_.newton_iterations_max, r.newton_iterations);
    ++tally_.step_attempts;
    last_iterations_ += r.newton_iterations;
    if (!r.ok()) {
      const bool retry = reduction_.enabled && retryable(raw.status);
      if (retry && level_ < reduction_.max_halvings) {
        ++level_;
        successes_ = 0;
        ++tally_.step_reductions;
        tally_.smallest_step = std::min(tally_.smallest_step, std::ldexp(std::abs(dt_), -level_));
        logger()->info("step reduced to {:.6g} s (dt / 2^{}): {}", std::ldexp(dt_, -level_), level_,
                       describe_failure(r, t_sub, interval));
        continue;
      }
      Failure f = make_failure(r, t_sub, interval);
      if (retry) f.reason += " (after " + std::to_string(level_) + " step halvings)";
      return f;
    }
    last_step_ = h;
    last_start_.swap(attempt_start_);
    const bool done = h == remaining;
    remaining -= h;
    if (level_ > 0) {
      ++tally_.reduced_steps;
      if (++successes_ >= reduction_.grow_after) {
        --level_;  // grow back
        successes_ = 0;
      }
    }
    if (done) return std::nullopt;
  }
}

double IntervalStepper::last_step() const {
  return scheme_.last_substep_start() ? scheme_.last_substep() : last_step_;
}

const Vector& IntervalStepper::last_step_start() const {
  const Vector* q = scheme_.last_substep_start();
  return q ? *q : last_start_;
}

}  // namespace hamilton
