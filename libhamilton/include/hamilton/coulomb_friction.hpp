#pragma once
// Coulomb friction at a contact in the endpoint step (docs/theory.md, Coulomb
// friction). A frictional contact is a unilateral constraint whose rows are
// [gap, t_1, t_2]: the gap and the contact point's two tangential
// coordinates (m; Constraint::friction_coefficient() > 0). Over a step the
// point slips by s = g_t(q2) - g_t(q1). Its tangential rows are
//
//   sticking (Held):   g_t(q2) - g_t(q1) = 0           |lambda_t| <= mu |lambda_n|
//   sliding:           lambda_t = -mu lambda_n s / |s|_eps
//
// (|s|_eps = sqrt(|s|^2 + eps^2)): the friction force -lambda_t opposes the
// slip with magnitude mu times the normal force, so its work over the step is
// -mu |lambda_n| |s|^2 / |s|_eps <= 0 and the energy never increases; while
// sticking it does no work at all. CoulombFriction below is the active set of
// these modes at step ends (what ContactScheme asks after each solve).

#include <vector>

#include "hamilton/state.hpp"
#include "hamilton/system.hpp"

namespace hamilton {

/// How a unilateral row takes part in the endpoint step.
enum class UnilateralMode : char {
  Inactive,  ///< lambda = 0 (apart, or a contact's tangents while it is apart)
  Active,    ///< g(q2) = 0 (a gap in contact)
  Held,      ///< g(q2) = g(q1) (a tangential row sticking: no slip over the step)
  Sliding,   ///< lambda_t = -mu lambda_n s/|s|_eps (a tangential row sliding)
  /// In contact (a gap) or sticking (a tangent) but held by dependency: its
  /// gradient lies in the span of the rows the step solves for, which keep
  /// it at zero (a box's fourth corner); lambda = 0, like Inactive, in the
  /// step (ContactScheme picks these rows, docs/theory.md).
  Implied,
};

/// Whether a row of this mode is solved for in the step (its multiplier free).
inline bool solved(UnilateralMode m) {
  return m == UnilateralMode::Active || m == UnilateralMode::Held || m == UnilateralMode::Sliding;
}

/// |s|_eps's eps (m): far below any slip the sliding law is used for (a
/// contact whose slip falls to CoulombFriction::kStickSlip sticks), far
/// above the round-off of a slip (1e-16 m near the origin).
inline constexpr double kSlipSmoothing = 1e-13;

class HamiltonScheme;

/// The frictional contacts of a system and their sticking/sliding modes.
class CoulombFriction {
 public:
  /// A contact sliding less than this over a step (m) sticks instead.
  static constexpr double kStickSlip = 1e-11;

  explicit CoulombFriction(const System& system);
  bool empty() const { return contacts_.empty(); }
  /// True for a contact's tangential row (not a gap: no impacts, no release).
  bool is_tangent(int row) const { return tangent_[static_cast<std::size_t>(row)] != 0; }

  /// A new step: every contact may switch once each way (no chattering).
  void begin_step();
  /// Tangents follow their gap: apart -> Inactive; in contact and not yet
  /// sliding -> Held (a contact starts sticking).
  void follow_gaps(HamiltonScheme& step) const;
  /// After a converged step from `start`: a sticking contact outside the
  /// cone slides, a sliding one that barely slipped sticks. True when a mode
  /// changed (the step is to be taken again); counts the switches. The
  /// sticking contacts of one body on one plane share one cone (their
  /// forces are statically indeterminate, docs/theory.md): they slide
  /// together when their resultant tangential force leaves mu times their
  /// resultant normal force.
  bool switch_modes(HamiltonScheme& step, const State& start, long& slides, long& sticks);
  /// After a failed step: sliding contacts that may still switch stick
  /// (the sliding law has no solution when the contact should stop). True
  /// when one did.
  bool stick_after_failure(HamiltonScheme& step, long& sticks);
  /// The work friction took over the step from `start` to the scheme's
  /// state (J, >= 0): sum over tangential rows of lambda_t . s.
  double dissipated_work(const HamiltonScheme& step, const State& start) const;

 private:
  struct Contact {
    int normal;   // unilateral row of the gap
    int tangent;  // the first of its two tangential rows
    double mu;
    const Constraint* constraint;
    int to_slide = 1, to_stick = 1;  // switches left in this step
  };
  void slip(const Contact& c, const State& start, const State& end, double s[2]) const;
  // Both tangents sticking, solved for or implied.
  static bool sticking(const HamiltonScheme& step, const Contact& c);
  // The contacts sharing a cone with each (same body, plane and mu) at q:
  // group_[i] is the first contact of i's group.
  void find_groups(const State& s);
  std::vector<Contact> contacts_;
  std::vector<int> group_;
  std::vector<char> tangent_;
};

}  // namespace hamilton
