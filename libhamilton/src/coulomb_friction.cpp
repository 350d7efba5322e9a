#include "hamilton/coulomb_friction.hpp"

#include <algorithm>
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
  if (c.constraint->rolls()) {
    Eigen::Vector2d slip;
    Matrix dS(2, k);
    c.constraint->rolling_slip(q1, q2, slip, dS);
    s[0] = slip[0];
    s[1] = slip[1];
    return;
  }
  c.constraint->evaluate(q1, start.t, g1);
  c.constraint->evaluate(q2, end.t, g2);
  s[0] = g2[1] - g1[1];
  s[1] = g2[2] - g1[2];
}

bool CoulombFriction::sticking(const HamiltonScheme& step, const Contact& c) {
  for (int k = 0; k < 2; ++k) {
    const UnilateralMode m = step.unilateral_mode(c.tangent + k);
    if (m != UnilateralMode::Held && m != UnilateralMode::Implied) return false;
  }
  return true;
}

void CoulombFriction::find_groups(const State& s) {
  // The rows' gradients in the body's translation coordinates (the first
  // three of a particle's or a rigid body's) are the contact's normal and
  // tangents in the world: equal ones are one plane.
  std::vector<Matrix> frame(contacts_.size());
  group_.assign(contacts_.size(), 0);
  for (std::size_t i = 0; i < contacts_.size(); ++i) {
    const Constraint& con = *contacts_[i].constraint;
    group_[i] = static_cast<int>(i);
    if (con.bodies().size() != 1 || con.local_size() < 3) continue;
    Vector q(con.local_size());
    Matrix G(3, con.local_size());
    gather(con, s.q, q);
    con.jacobian(q, s.t, G);
    frame[i] = G.leftCols<3>();
    for (std::size_t j = 0; j < i; ++j)
      if (frame[j].size() != 0 && contacts_[j].constraint->bodies() == con.bodies() &&
          contacts_[j].mu == contacts_[i].mu && (frame[j] - frame[i]).norm() <= 1e-12) {
        group_[i] = group_[j];
        break;
      }
  }
}

bool CoulombFriction::switch_modes(HamiltonScheme& step, const State& start, long& slides,
                                   long& sticks) {
  bool changed = false;
  const Vector& lambda = step.unilateral_lambda();
  find_groups(start);
  // Each group's resultant: tangential (2) and normal multipliers. A contact
  // pushes with -lambda_n >= 0; sticking needs the tangential force inside
  // the cone |lambda_t| <= mu (-lambda_n), here for the group's resultant.
  std::vector<double> sum(3 * contacts_.size(), 0.0);
  for (std::size_t i = 0; i < contacts_.size(); ++i) {
    const Contact& c = contacts_[i];
    if (!step.unilateral_active(c.normal) || !sticking(step, c)) continue;
    const auto g = static_cast<std::size_t>(3 * group_[i]);
    for (int k = 0; k < 3; ++k) sum[g + static_cast<std::size_t>(k)] += lambda[c.normal + k];
  }
  for (std::size_t i = 0; i < contacts_.size(); ++i) {
    Contact& c = contacts_[i];
    if (!step.unilateral_active(c.normal)) continue;
    const bool held = sticking(step, c);
    const UnilateralMode mode = held ? UnilateralMode::Held : step.unilateral_mode(c.tangent);
    UnilateralMode next = mode;
    if (held && c.to_slide > 0) {
      const double* group = &sum[static_cast<std::size_t>(3 * group_[i])];
      const double lt = std::hypot(group[1], group[2]);
      const double cone = c.mu * std::max(-group[0], 0.0);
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
  // The contacts' own step work (Constraint::step_work), which the energy
  // account books too: -lambda . (g(q2) - g(q1)), or with the slip for a
  // rolling contact; the gaps' terms vanish, the tangents' are -lambda_t . s.
  double work = 0.0;
  const Vector& lambda = step.unilateral_lambda();
  const State& end = step.state();
  for (const Contact& c : contacts_) {
    if (step.unilateral_mode(c.tangent) == UnilateralMode::Inactive) continue;
    const int k = c.constraint->local_size();
    Vector q1(k), q2(k), scratch(6);
    gather(*c.constraint, start.q, q1);
    gather(*c.constraint, end.q, q2);
    work -= c.constraint->step_work(q1, q2, start.t, end.t - start.t, lambda.segment(c.normal, 3),
                                    scratch);
  }
  return work;
}

}  // namespace hamilton
