#pragma once
// A scheme that cannot hold contacts and joint limits (midpoint, implicit,
// CVODE, IDA; the composed and adaptive endpoint steps, whose sub-steps do
// not locate impacts) runs a system that has them while none is reached:
// the guard checks every gap at the step ends, and the first one that
// closes below zero ends the run with a one-line reason naming the contact
// or limit. Until then the unilateral rows exert no force in any scheme
// (lambda = 0 while a gap is open), so that stretch is the same motion the
// endpoint step with its active set computes; a run that never reaches a
// stop (a baseline study of a short swing) needs no switch. A start that
// already violates one is refused, as the endpoint step refuses it.

#include <memory>
#include <string>
#include <vector>

#include "hamilton/scheme.hpp"

namespace hamilton {

/// Throws ModelError when a unilateral row of `system` is violated at s0 by
/// more than `tolerance` (m, through Constraint::gap_scale): the row, its
/// component and what to change, in one line.
void check_unilateral_start(const System& system, const State& s0, double tolerance);

class UnilateralGuard final : public Scheme {
 public:
  /// `inner` runs `system` (which has unilateral rows); `who` names it and
  /// says why it cannot hold them ("the cvode scheme (a baseline without
  /// unilateral rows)"), for the reason a reached row gives.
  UnilateralGuard(const System& system, std::unique_ptr<Scheme> inner, std::string who);
  friend void check_unilateral_start(const System&, const State&, double);

  std::string_view name() const override { return inner_->name(); }
  std::string description() const override;
  void initialize(const State& s0) override;
  StepReport advance(double h) override;
  const State& state() const override { return inner_->state(); }
  long internal_steps() const override { return inner_->internal_steps(); }
  const Vector* last_substep_start() const override { return inner_->last_substep_start(); }
  double last_substep() const override { return inner_->last_substep(); }
  const EnergyAccount* energy_account() const override { return inner_->energy_account(); }
  const Scheme& inner() const { return *inner_; }

 private:
  struct GapRow {  // a unilateral row that is a gap (not a friction tangent)
    int row;       // among the system's unilateral rows
    const Constraint* constraint;
    int local;     // its row in the constraint
    double scale;  // Constraint::gap_scale
  };
  static std::vector<GapRow> gap_rows(const System& system);
  const System& system_;
  std::unique_ptr<Scheme> inner_;
  std::string who_;
  std::vector<GapRow> rows_;
  Vector phi_;
};

}  // namespace hamilton
