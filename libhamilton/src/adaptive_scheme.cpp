#include "hamilton/adaptive_scheme.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hamilton/errors.hpp"

namespace hamilton {

AdaptiveScheme::AdaptiveScheme(std::unique_ptr<EndpointStep> step, const Composition& composition,
                               const AdaptiveOptions& adaptive)
    : inner_(std::move(step), composition), options_(adaptive) {
  if (!(adaptive.rtol > 0.0) || !(adaptive.atol >= 0.0) || !std::isfinite(adaptive.rtol) ||
      !std::isfinite(adaptive.atol))
    throw ModelError("adaptive endpoint scheme: rtol must be > 0 and atol >= 0");
}

std::string AdaptiveScheme::description() const {
  char buf[96];
  std::snprintf(buf, sizeof buf, ", adaptive (step doubling, rtol %g, atol %g)", options_.rtol,
                options_.atol);
  return inner_.description() + buf;
}

void AdaptiveScheme::initialize(const State& s0) {
  inner_.initialize(s0);
  h_ = options_.initial_step;
  previous_error_ = 1.0;
  previous_rejected_ = false;
  accepted_ = rejected_ = failures_ = 0;
  smallest_ = largest_ = 0.0;
}

double AdaptiveScheme::error_norm(const State& halves) const {
  // The halves' local error is the difference / (2^p - 1) (their error
  // h^(p+1) 2^-p against the whole step's h^(p+1)), weighted as CVODE does.
  // Positions only: the step-end velocity's component off the velocity
  // constraint flips sign every step (G v = O(h^2)), so one step and two
  // half steps differ there by O(h^2) whatever the order (docs/theory.md).
  const double scale = 1.0 / (std::ldexp(1.0, inner_.order()) - 1.0);
  const State& s0 = start_.state;
  double sum = 0.0;
  const Index n = halves.q.size();
  for (Index i = 0; i < n; ++i) {
    const double w =
        options_.atol + options_.rtol * std::max(std::abs(halves.q[i]), std::abs(s0.q[i]));
    const double e = scale * (halves.q[i] - q_whole_[i]) / w;
    sum += e * e;
  }
  return n > 0 ? std::sqrt(sum / double(n)) : 0.0;
}

StepReport AdaptiveScheme::advance(double H) {
  StepReport total;
  const double t_end = state().t + H;
  if (!(h_ > 0.0)) h_ = std::abs(H);
  const double k = inner_.order() + 1.0;  // order of the local error
  for (;;) {
    const double remaining = t_end - state().t;
    const bool last = h_ >= std::abs(remaining) * (1.0 - 1e-9);
    const double h = last ? remaining : std::copysign(h_, H);
    inner_.save(start_);
    StepReport r = inner_.advance(h);
    total.newton_iterations += r.newton_iterations;
    if (r.ok()) {
      q_whole_ = state().q;
      inner_.restore(start_);
      r = inner_.advance(0.5 * h);
      total.newton_iterations += r.newton_iterations;
      if (r.ok()) {
        r = inner_.advance(0.5 * h);
        total.newton_iterations += r.newton_iterations;
      }
    }
    if (!r.ok()) {
      // Newton failed at this size: smaller, as step reduction does.
      inner_.restore(start_);
      ++failures_;
      h_ = 0.25 * std::abs(h);
      if (h_ < options_.min_step) {
        char buf[128];
        std::snprintf(buf, sizeof buf, " (adaptive step down to %.3g s)", h_);
        r.reason += buf;
        r.newton_iterations = total.newton_iterations;
        return r;
      }
      previous_rejected_ = true;
      continue;
    }
    const double err = std::max(error_norm(state()), 1e-10);
    if (err > 1.0) {
      inner_.restore(start_);
      ++rejected_;
      h_ = std::abs(h) * std::max(0.2, 0.9 * std::pow(err, -1.0 / k));
      previous_rejected_ = true;
      if (h_ < options_.min_step) {
        StepReport fail;
        fail.status = StepStatus::NotConverged;
        char buf[160];
        std::snprintf(buf, sizeof buf,
                      "adaptive step: the local error needs a step below %.3g s (min_step)", h_);
        fail.reason = buf;
        fail.newton_iterations = total.newton_iterations;
        return fail;
      }
      continue;
    }
    // Accepted: the PI controller (Gustafsson) proposes the next size.
    ++accepted_;
    const double a = std::abs(h);
    smallest_ = accepted_ == 1 ? a : std::min(smallest_, a);
    largest_ = std::max(largest_, a);
    double factor = 0.9 * std::pow(err, -0.7 / k) * std::pow(previous_error_, 0.4 / k);
    factor = std::clamp(factor, 0.2, previous_rejected_ ? 1.0 : 5.0);
    const double proposal = a * factor;
    // A step cut short to land on t_end does not shrink the next one.
    h_ = last ? std::max(h_, proposal) : proposal;
    previous_error_ = err;
    previous_rejected_ = false;
    if (last) {
      inner_.set_time(t_end);
      return total;
    }
  }
}

}  // namespace hamilton
