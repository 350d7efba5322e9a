#pragma once
// One output interval of a run, shared by simulate() (the command line) and
// the embedding API's Simulation::step(), so both step, reduce and fail the
// same way. Without step reduction an interval is one step of its length.
// With it, a step whose Newton iteration fails is retried at dt / 2^level
// (level + 1 each time, up to max_halvings), and the level drops by one
// after grow_after successes in a row, so the size grows back by doubling;
// the interval still ends exactly at its end (docs/stability.md).

#include <chrono>
#include <optional>
#include <string>

#include "hamilton/scheme.hpp"

namespace hamilton {

/// A step that could not be taken: where, and why.
struct Failure {
  double time = 0.0;                   ///< s, start of the step that failed
  long step = 0;                       ///< 1-based index of the interval that failed
  StepStatus status = StepStatus::Ok;  ///< the kind of failure
  std::string reason;                  ///< one line, the text the command line prints
  /// The equation with the largest normalised residual (empty when unknown,
  /// e.g. an energy-limit stop or a SUNDIALS failure).
  std::string component, equation;
  double residual = 0.0;  ///< its normalised residual
};

/// Halve-and-retry on a failed step (off by default).
struct StepReduction {
  bool enabled = false;   ///< off by default: a failed step ends the run
  int max_halvings = 10;  ///< smallest step: dt / 2^max_halvings
  int grow_after = 4;     ///< successful steps at a reduced size before doubling it
};

/// Counts over all intervals an IntervalStepper took.
struct StepTally {
  long step_reductions = 0;          ///< halvings after a failed step (each logged)
  long reduced_steps = 0;            ///< steps taken below dt (sub-steps of a reduced interval)
  double smallest_step = 0.0;        ///< s
  long newton_iterations_total = 0;  ///< over all steps, failed attempts included
  int newton_iterations_max = 0;     ///< in one step, failed attempts included
  long step_attempts = 0;            ///< steps tried, failed attempts included
  std::chrono::steady_clock::duration in_scheme{0};  ///< time inside Scheme::advance()
};

/// Takes the dt intervals of a run on one scheme, with step reduction.
class IntervalStepper {
 public:
  /// dt (s): the nominal step, the base of the reduced sizes dt / 2^level.
  IntervalStepper(Scheme& scheme, double dt, const StepReduction& reduction);

  /// Advances the scheme by `length` s (dt, or a shorter last interval; negative:
  /// backward, for the Hamilton's-law schemes, with the reduced sizes negative too);
  /// `interval` is its 1-based index for messages. On failure the scheme
  /// holds the state of the last successful sub-step (a non-finite state
  /// left by a step that said Ok is reported, not retried).
  std::optional<Failure> advance(double length, long interval);

  /// Counts over all intervals so far.
  const StepTally& tally() const { return tally_; }
  /// Newton iterations of the last advance() (all its sub-steps).
  int last_newton_iterations() const { return last_iterations_; }
  /// s, the size of the last successful sub-step, and the coordinates at its
  /// start: the step the scheme's multipliers belong to.
  /// For a composed or adaptive scheme: its last sub-step (Scheme::last_substep()).
  double last_step() const;
  const Vector& last_step_start() const;

 private:
  Scheme& scheme_;
  double dt_;
  StepReduction reduction_;
  int level_ = 0;      ///< current step is dt / 2^level
  int successes_ = 0;  ///< steps in a row at this level
  StepTally tally_;
  int last_iterations_ = 0;
  double last_step_ = 0.0;
  Vector last_start_, attempt_start_;
};

}  // namespace hamilton
