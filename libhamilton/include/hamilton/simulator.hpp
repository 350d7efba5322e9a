#pragma once
// Runs a scheme from a consistent initial state for a duration, feeding an
// observer and accumulating the metrics. A failed step ends the run with a
// reason naming the time, the step and the worst equation; nothing is
// thrown for a numerical failure. Each dt interval is taken by an
// IntervalStepper (step reduction there); output and metrics stay on the dt
// grid (docs/stability.md).

#include <atomic>
#include <functional>
#include <optional>
#include <string>

#include "hamilton/contact_scheme.hpp"
#include "hamilton/interval_stepper.hpp"
#include "hamilton/metrics.hpp"
#include "hamilton/scheme.hpp"

namespace hamilton {

/// What simulate() did: counts, the metrics' statistics, timings, a failure.
struct RunSummary {
  std::string scheme;              ///< its name
  double dt = 0.0;                 ///< s
  double duration = 0.0;           ///< s, as requested
  long steps = 0;                  ///< completed steps (output intervals for SUNDIALS)
  long internal_steps = 0;         ///< integrator steps
  bool completed = false;          ///< the whole duration was simulated
  std::optional<Failure> failure;  ///< why not, when not
  double energy_scale = 0.0;       ///< J, the scale of the relative energy changes
  double initial_energy = 0.0;     ///< J
  /// Relative energy change, the same with v projected, max |g| (m) and
  /// max |G v + g_t| (m/s), over the reported states.
  SeriesStats energy, energy_projected, position, velocity;
  /// The relative energy balance (E - E0 + dissipated - supplied) / scale
  /// over the reported states (docs/theory.md, energy accounts).
  SeriesStats balance;
  EnergyAccount work;  ///< J over the run: dissipated, and supplied by loads and drives
  /// The work is the scheme's own (Scheme::energy_account()), so the balance
  /// is exact; false: estimated from the reported states (the baselines).
  bool energy_account_exact = false;
  std::optional<double> energy_growth_time;  ///< first |balance| > 1e-3
  long step_reductions = 0;                  ///< halvings after a failed step (each logged)
  long reduced_steps = 0;            ///< steps taken below dt (sub-steps of a reduced interval)
  double smallest_step = 0.0;        ///< s
  long newton_iterations_total = 0;  ///< over all steps
  int newton_iterations_max = 0;     ///< in one step, failed attempts included
  long step_attempts = 0;            ///< steps tried, failed attempts included (the
                                     ///< average per step is total / step_attempts)
  double wall_seconds = 0.0;         ///< whole run including diagnostics and output
  double step_seconds = 0.0;         ///< time inside the scheme's advance() only
  /// Contacts and joint limits: impacts and the energy they took (a scheme
  /// with unilateral rows only).
  std::optional<ContactTally> contacts;
  /// step_seconds / steps.
  double seconds_per_step() const { return steps ? step_seconds / double(steps) : 0.0; }
};

/// Sees the initial state and every reported state of a run (a CSV writer, a plot).
class Observer {
 public:
  virtual ~Observer() = default;
  /// Called once with the consistent initial state.
  virtual void on_start(const System&, const State&) {}
  /// Called after every dt step with its sample and the metrics so far.
  virtual void on_step(const State& s, const Sample& sample, const MetricsAccumulator& m) = 0;
};

/// How simulate() runs.
struct RunOptions {
  double dt = 1e-3;           ///< s, the step (output interval for SUNDIALS)
  double duration = 1.0;      ///< s
  double energy_scale = 0.0;  ///< <= 0: |E_0|
  /// Stop with status Diverged once the relative |balance| (|dE| for a
  /// conservative system) exceeds this (0: never): an energy change by the
  /// whole scale that no work accounts for is divergence.
  double energy_limit = 0.0;
  StepReduction step_reduction;  ///< halve and retry failed steps (off by default)
  /// Observers see the velocities projected M-orthogonally onto the velocity
  /// constraint (G v + g_t = 0); the scheme's state and the metrics are untouched.
  bool project_velocities = false;
  /// Called about every 1% of the run with the fraction done.
  std::function<void(double)> progress;
  /// When set (from any thread, or a signal handler: it is lock-free), the
  /// run stops before its next step with status Interrupted; the steps done
  /// are in the summary and were all given to the observer. Not owned.
  const std::atomic<bool>* cancel = nullptr;
};

/// The most steps a run may have: every step time t0 + k dt stays distinct.
inline constexpr long kMaxSteps = 1L << 50;

/// The number of dt steps covering `duration` (s): ceil(duration / dt), a
/// ratio within 1e-9 of a whole number counting as whole; when dt does not
/// divide the duration, the last step is shortened to land on it. Throws
/// ModelError, the reason naming dt and duration with their values, unless
/// both are finite and positive, dt <= duration and the count is at most
/// kMaxSteps. Callers say where the values came from.
long step_count(double dt, double duration);

/// s, the end of step k of n from t0: t0 + k dt, the last one t0 + duration.
/// From the index, so that a long run's times do not drift by round-off.
inline double step_end_time(double t0, double dt, double duration, long k, long n) {
  return k == n ? t0 + duration : t0 + static_cast<double>(k) * dt;
}

/// Runs `scheme` on `system` from the consistent state s0 for options.duration.
/// A numerical failure ends the run and is reported in the summary, not thrown.
RunSummary simulate(const System& system, Scheme& scheme, const State& s0,
                    const RunOptions& options, Observer* observer = nullptr);

}  // namespace hamilton
