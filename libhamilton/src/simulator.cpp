#include "hamilton/simulator.hpp"

#include <chrono>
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
// interval would not change it. Newton failures of a fixed step do depend
// on the step size, and leave the scheme's state as it was.
bool retryable(StepStatus s) { return s != StepStatus::SolverError && s != StepStatus::Ok; }

}  // namespace

RunSummary simulate(const System& system, Scheme& scheme, const State& s0,
                    const RunOptions& options, Observer* observer) {
  using clock = std::chrono::steady_clock;
  const auto wall_start = clock::now();
  RunSummary out;
  out.scheme = std::string(scheme.name());
  out.dt = options.dt;
  out.duration = options.duration;
  out.smallest_step = options.dt;

  MetricsAccumulator metrics(system, options.energy_scale);
  metrics.start(s0);
  scheme.initialize(s0);
  if (observer) observer->on_start(system, scheme.state());

  const StepReduction& reduce = options.step_reduction;
  const long n_steps = std::lround(options.duration / options.dt);
  const long progress_every = std::max(1L, n_steps / 100);
  clock::duration in_step{0};
  int level = 0;      // current step is dt / 2^level
  int successes = 0;  // steps in a row at this level
  for (long k = 1; k <= n_steps && !out.failure; ++k) {
    const double t_before = scheme.state().t;
    // The last step lands on the duration exactly.
    double remaining = (k == n_steps) ? options.duration - t_before : options.dt;
    // One output interval, in sub-steps while the step is reduced.
    for (bool interval_done = false; !interval_done;) {
      double h = level == 0 ? remaining : std::min(std::ldexp(options.dt, -level), remaining);
      if (remaining - h <= 1e-9 * h) h = remaining;  // land on the interval's end
      const double t_sub = scheme.state().t;
      const auto t0 = clock::now();
      // A step that reports Ok but leaves a non-finite state has moved the
      // scheme: it is a failure, but not one to retry from.
      const StepReport raw = scheme.advance(h);
      const StepReport r = check_finite(raw, scheme.state());
      in_step += clock::now() - t0;
      out.newton_iterations_total += r.newton_iterations;
      if (!r.ok()) {
        if (reduce.enabled && retryable(raw.status) && level < reduce.max_halvings) {
          ++level;
          successes = 0;
          ++out.step_reductions;
          out.smallest_step = std::min(out.smallest_step, std::ldexp(options.dt, -level));
          logger()->info("step reduced to {:.6g} s (dt / 2^{}): {}", std::ldexp(options.dt, -level),
                         level, describe_failure(r, t_sub, k));
          continue;
        }
        out.failure = make_failure(r, t_sub, k);
        if (reduce.enabled && retryable(raw.status))
          out.failure->reason += " (after " + std::to_string(level) + " step halvings)";
        break;
      }
      out.newton_iterations_max = std::max(out.newton_iterations_max, r.newton_iterations);
      interval_done = h == remaining;
      remaining -= h;
      if (level > 0) {
        ++out.reduced_steps;
        if (++successes >= reduce.grow_after) {
          --level;  // grow back
          successes = 0;
        }
      }
    }
    if (out.failure) break;
    ++out.steps;
    const Sample sample = metrics.observe(scheme.state());
    if (observer) observer->on_step(scheme.state(), sample, metrics);
    if (options.energy_limit > 0.0 && !(std::abs(sample.energy_change) <= options.energy_limit)) {
      out.failure = Failure{scheme.state().t,
                            k,
                            StepStatus::Diverged,
                            describe_energy_divergence(std::abs(sample.energy_change),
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
  out.energy_scale = metrics.energy_scale();
  out.initial_energy = metrics.initial_energy();
  out.energy = metrics.energy();
  out.energy_projected = metrics.energy_projected();
  out.position = metrics.position();
  out.velocity = metrics.velocity();
  out.energy_growth_time = metrics.first_exceed_time();
  out.step_seconds = std::chrono::duration<double>(in_step).count();
  out.wall_seconds = std::chrono::duration<double>(clock::now() - wall_start).count();
  return out;
}

}  // namespace hamilton
