#include "hamilton/coulomb_friction.hpp"

#include <cmath>

#include "hamilton/hamilton_scheme.hpp"

namespace hamilton {

CoulombFriction::CoulombFriction(const System& system)
    : tangent_(static_cast<std::size_t>(system.unilateral_row_count()), 0) {
  const auto& list = system.unilateral_constraints();
  for (std::size_t c = 0; c < list.size(); ++c) {
    const Constraint& con = *list[c];
    if (!(con.friction_coefficient() > 0.0) || con.rows() != 3) continue;
    const int r0 = system.unilateral_row_offset(c);
    contacts_.push_back({r0, r0 + 1, con.friction_coefficient(), &con});
    tangent_[static_cast<std::size_t>(r0 + 1)] = tangent_[static_cast<std::size_t>(r0 + 2)] = 1;
  }
}

void CoulombFriction::begin_step() {
  for (Contact& c : contacts_) c.to_slide = c.to_stick = 1;
}

void CoulombFriction::follow_gaps(HamiltonScheme& step) const {
  for (const Contact& c : contacts_) {
    const bool touching = step.unilateral_active(c.normal);
    const UnilateralMode now = step.unilateral_mode(c.tangent);
    const UnilateralMode want = !touching                         ? UnilateralMode::Inactive
                                : now == UnilateralMode::Inactive ? UnilateralMode::Held
                                                                  : now;
    if (want == now) continue;
    for (int k = 0; k < 2; ++k) step.set_unilateral_mode(c.tangent + k, want);
  }
}

void CoulombFriction::slip(const Contact& c, const State& start, const State& end,
                           double s[2]) const {
  const int k = c.constraint->local_size();
  Vector q1(k), q2(k), g1(3), g2(3);
  gather(*c.constraint, start.q, q1);
  gather(*c.constraint, end.q, q2);
  c.constraint->evaluate(q1, start.t, g1);
  c.constraint->evaluate(q2, end.t, g2);
  s[0] = g2[1] - g1[1];
  s[1] = g2[2] - g1[2];
}

bool CoulombFriction::switch_modes(HamiltonScheme& step, const State& start, long& slides,
                                   long& sticks) {
  bool changed = false;
  const Vector& lambda = step.unilateral_lambda();
  for (Contact& c : contacts_) {
    if (!step.unilateral_active(c.normal)) continue;
    const UnilateralMode mode = step.unilateral_mode(c.tangent);
    UnilateralMode next = mode;
    if (mode == UnilateralMode::Held && c.to_slide > 0) {
      // The contact pushes with -lambda_n >= 0; sticking needs a tangential
      // force inside the cone |lambda_t| <= mu (-lambda_n).
      const double lt = std::hypot(lambda[c.tangent], lambda[c.tangent + 1]);
      const double cone = c.mu * std::max(-lambda[c.normal], 0.0);
      if (lt > cone * (1.0 + 1e-9)) next = UnilateralMode::Sliding;
    } else if (mode == UnilateralMode::Sliding && c.to_stick > 0) {
      double s[2];
      slip(c, start, step.state(), s);
      if (std::hypot(s[0], s[1]) < kStickSlip) next = UnilateralMode::Held;
    }
    if (next == mode) continue;
    (next == UnilateralMode::Sliding ? c.to_slide : c.to_stick) -= 1;
    ++(next == UnilateralMode::Sliding ? slides : sticks);
    for (int k = 0; k < 2; ++k) step.set_unilateral_mode(c.tangent + k, next);
    changed = true;
  }
  return changed;
}

bool CoulombFriction::stick_after_failure(HamiltonScheme& step, long& sticks) {
  bool changed = false;
  for (Contact& c : contacts_) {
    if (step.unilateral_mode(c.tangent) != UnilateralMode::Sliding || c.to_stick <= 0) continue;
    --c.to_stick;
    ++sticks;
    for (int k = 0; k < 2; ++k) step.set_unilateral_mode(c.tangent + k, UnilateralMode::Held);
    changed = true;
  }
  return changed;
}

double CoulombFriction::dissipated_work(const HamiltonScheme& step, const State& start) const {
  // E2 - E1 = -sum_r lambda_r (g_r(q2) - g_r(q1)) over the rows (docs/theory.md):
  // the gaps' terms vanish, the tangents' are -lambda_t . s.
  double work = 0.0;
  const Vector& lambda = step.unilateral_lambda();
  for (const Contact& c : contacts_) {
    if (step.unilateral_mode(c.tangent) == UnilateralMode::Inactive) continue;
    double s[2];
    slip(c, start, step.state(), s);
    work += lambda[c.tangent] * s[0] + lambda[c.tangent + 1] * s[1];
  }
  return work;
}

}  // namespace hamilton
