#pragma once
// The energy account of a run (docs/theory.md, "Energy accounts"): the work
// of the non-conservative elements over the steps, split into what was
// dissipated (dampers, drag, friction, impact losses) and what loads and
// drives supplied, so that the balance
//
//   B = E - E0 + dissipated - supplied
//
// is zero to round-off for the endpoint step whatever the model: each
// element's work is counted exactly as it enters the step equations.

#include <vector>

#include "hamilton/types.hpp"

namespace hamilton {

class System;
class Force;
class Constraint;

/// How an element's work enters the energy account.
enum class WorkKind {
  None,         ///< does no work (ideal constraints; a potential's work is part of E)
  Dissipation,  ///< takes energy out (dampers, drag, friction): -W is dissipated
  Supply,       ///< a load or a drive: its work W, of either sign, is supplied
};

/// Work of a run's non-conservative elements since the scheme started, J.
struct EnergyAccount {
  double dissipated = 0.0;  ///< J taken out by dissipative elements and impacts (>= 0 to round-off)
  double supplied = 0.0;    ///< J of work done by loads and drives (either sign)
};

/// Adds one step's work to an account: every force's Force::step_work and
/// every working constraint's Constraint::step_work, sorted by their
/// work_kind(). Built once per system; add_step() does not allocate.
class StepWorkMeter {
 public:
  StepWorkMeter() = default;
  explicit StepWorkMeter(const System& system);
  /// No element of the system does work (nothing to count).
  bool empty() const { return forces_.empty() && constraints_.empty(); }
  /// The step from q1 at t1 by dq over h (s, negative for a backward
  /// sub-step), with its multipliers lambda (System rows) and those of the
  /// unilateral rows (may be empty when there are none).
  void add_step(const Vector& q1, const VectorView& dq, double t1, double h, const Vector& lambda,
                const Vector& unilateral_lambda, EnergyAccount& account);

 private:
  struct WorkingConstraint {
    const Constraint* c;
    int row;  // first row in its multiplier vector
    bool unilateral;
  };
  std::vector<const Force*> forces_;
  std::vector<WorkingConstraint> constraints_;
  Vector qm_, vm_;        // the step's midpoint and mean rate (forces only)
  Vector a_, b_, c_, d_;  // local scratch, the largest element's size
};

/// Adds W of an element of kind `kind` to `account`.
inline void book(WorkKind kind, double work, EnergyAccount& account) {
  if (kind == WorkKind::Dissipation)
    account.dissipated -= work;
  else if (kind == WorkKind::Supply)
    account.supplied += work;
}

}  // namespace hamilton
