#include "hamilton/simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>

#include "hamilton/errors.hpp"
#include "hamilton/initial_conditions.hpp"
#include "hamilton/step_failure.hpp"

namespace hamilton {

long step_count(double dt, double duration) {
  std::ostringstream why;
  why.precision(6);
  if (!(std::isfinite(dt) && dt > 0.0))
    why << "the step dt must be a positive finite number of seconds, got " << dt;
  else if (!(std::isfinite(duration) && duration > 0.0))
    why << "the duration must be a positive finite number of seconds, got " << duration;
  else if (dt > duration)
    why << "the step dt = " << dt << " s is longer than the duration " << duration << " s";
  if (!why.str().empty()) throw ModelError(why.str());
  const double ratio = duration / dt;
  const double whole = std::round(ratio);
  const double steps = std::abs(ratio - whole) <= 1e-9 * whole ? whole : std::ceil(ratio);
  if (!(steps <= static_cast<double>(kMaxSteps))) {
    why << "duration " << duration << " s / dt " << dt << " s = " << ratio
        << " steps is more than a run can take (at most 2^50 = " << double(kMaxSteps)
        << ", so that every step time is distinct)";
    throw ModelError(why.str());
  }
  return std::max(1L, static_cast<long>(steps));
}

RunSummary simulate(const System& system, Scheme& scheme, const State& s0,
                    const RunOptions& options, Observer* observer) {
  using clock = std::chrono::steady_clock;
  const auto wall_start = clock::now();
  RunSummary out;
  out.scheme = std::string(scheme.name());
  out.dt = options.dt;
  out.duration = options.duration;

  MetricsAccumulator metrics(system, options.energy_scale);
  scheme.initialize(s0);
  metrics.start(s0, scheme.energy_account());
  if (observer) observer->on_start(system, scheme.state());

  IntervalStepper stepper(scheme, options.dt, options.step_reduction);
  std::optional<VelocityProjector> projector;
  State projected;  // what the observer sees with project_velocities
  if (options.project_velocities && system.constraint_count() > 0) projector.emplace(system);
  const long n_steps = step_count(options.dt, options.duration);
  const long progress_every = std::max(1L, n_steps / 100);
  const double t0 = scheme.state().t;
  for (long k = 1; k <= n_steps && !out.failure; ++k) {
    if (options.cancel && options.cancel->load(std::memory_order_relaxed)) {
      out.failure = Failure{scheme.state().t,
                            k,
                            StepStatus::Interrupted,
                            describe_interruption(scheme.state().t, k),
                            {},
                            {},
                            0.0};
      break;
    }
    // Each step ends on its place of the grid, the last on the duration.
    const double length =
        step_end_time(t0, options.dt, options.duration, k, n_steps) - scheme.state().t;
    out.failure = stepper.advance(length, k);
    if (out.failure) break;
    ++out.steps;
    const Sample sample = metrics.observe(scheme.state(), scheme.energy_account());
    if (observer && projector) {
      projected = scheme.state();
      projected.v = projector->project(scheme.state());
      observer->on_step(projected, sample, metrics);
    } else if (observer) {
      observer->on_step(scheme.state(), sample, metrics);
    }
    if (options.energy_limit > 0.0 && !(std::abs(sample.balance) <= options.energy_limit)) {
      out.failure = Failure{scheme.state().t,
                            k,
                            StepStatus::Diverged,
                            describe_energy_divergence(std::abs(sample.balance),
                                                       options.energy_limit, scheme.state().t, k),
                            {},
                            {},
                            0.0};
      break;
    }
    if (options.progress && k % progress_every == 0) options.progress(double(k) / double(n_steps));
  }
  out.completed = !out.failure.has_value();
  out.internal_steps = scheme.internal_steps();
  if (const ContactTally* c = scheme.contacts()) {
    out.contacts = *c;
    out.contacts->events.clear();  // the summary keeps the counts; the scheme has the log
  }
  out.energy_scale = metrics.energy_scale();
  out.initial_energy = metrics.initial_energy();
  out.energy = metrics.energy();
  out.energy_projected = metrics.energy_projected();
  out.position = metrics.position();
  out.velocity = metrics.velocity();
  out.balance = metrics.balance();
  out.work = metrics.work();
  out.energy_account_exact = scheme.energy_account() != nullptr;
  out.energy_growth_time = metrics.first_exceed_time();
  const StepTally& tally = stepper.tally();
  out.step_reductions = tally.step_reductions;
  out.reduced_steps = tally.reduced_steps;
  out.smallest_step = tally.smallest_step;
  out.newton_iterations_total = tally.newton_iterations_total;
  out.newton_iterations_max = tally.newton_iterations_max;
  out.step_attempts = tally.step_attempts;
  out.step_seconds = std::chrono::duration<double>(tally.in_scheme).count();
  out.wall_seconds = std::chrono::duration<double>(clock::now() - wall_start).count();
  return out;
}

}  // namespace hamilton
