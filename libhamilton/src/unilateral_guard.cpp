#include "hamilton/unilateral_guard.hpp"

#include <sstream>

#include "hamilton/contact_scheme.hpp"
#include "hamilton/errors.hpp"

namespace hamilton {

namespace {

bool is_joint_limit(const Constraint& c) { return c.type() == "joint_limit"; }

std::string number(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

}  // namespace

// A frictional contact's rows 1 and 2 are tangent coordinates, not gaps.
std::vector<UnilateralGuard::GapRow> UnilateralGuard::gap_rows(const System& system) {
  std::vector<GapRow> rows;
  const auto& list = system.unilateral_constraints();
  for (std::size_t c = 0; c < list.size(); ++c)
    for (int r = 0; r < list[c]->rows(); ++r)
      if (r == 0 || !(list[c]->friction_coefficient() > 0.0))
        rows.push_back(
            {system.unilateral_row_offset(c) + r, list[c].get(), r, list[c]->gap_scale(r)});
  return rows;
}

void check_unilateral_start(const System& system, const State& s0, double tolerance) {
  Vector phi(system.unilateral_row_count());
  system.gaps(s0.q, s0.t, phi);
  for (const UnilateralGuard::GapRow& g : UnilateralGuard::gap_rows(system)) {
    const double gap = phi[g.row] * g.scale;
    if (gap >= -tolerance) continue;
    const Constraint& c = *g.constraint;
    if (is_joint_limit(c))
      throw ModelError("'" + c.name() + "': the " + c.row_label(g.local) + " is violated by " +
                       number(-gap) + " at t = " + number(s0.t) +
                       " s: start the joint inside its limits (a URDF include's joint_positions), "
                       "or switch URDF limits off with include: {joint_limits: false}");
    throw ModelError("joint '" + c.name() + "' (" + c.row_label(g.local) +
                     ") starts penetrating by " + number(-gap) + " m at t = " + number(s0.t) +
                     " s: move the bodies apart so that every gap is >= 0");
  }
}

UnilateralGuard::UnilateralGuard(const System& system, std::unique_ptr<Scheme> inner,
                                 std::string who)
    : system_(system), inner_(std::move(inner)), who_(std::move(who)), rows_(gap_rows(system)) {}

std::string UnilateralGuard::description() const {
  return inner_->description() + "; stops when a contact or joint limit is reached (" + who_ +
         " cannot hold them)";
}

void UnilateralGuard::initialize(const State& s0) {
  check_unilateral_start(system_, s0, ContactOptions{}.touch_tolerance);
  phi_.resize(system_.unilateral_row_count());
  inner_->initialize(s0);
}

StepReport UnilateralGuard::advance(double h) {
  StepReport r = inner_->advance(h);
  if (!r.ok()) return r;
  const State& s = inner_->state();
  system_.gaps(s.q, s.t, phi_);
  const double tolerance = ContactOptions{}.touch_tolerance;
  for (const GapRow& g : rows_) {
    if (phi_[g.row] * g.scale >= -tolerance) continue;
    const Constraint& c = *g.constraint;
    r.status = StepStatus::ContactReached;
    r.worst = system_.unilateral_origin(g.row);
    // The time is the failure's (the step's start, step_failure.hpp).
    r.reason = "'" + c.name() + "' (" + c.row_label(g.local) + ") reached: " + who_ +
               " cannot hold it; run the endpoint scheme of order 2" +
               (is_joint_limit(c)
                    ? std::string(", or switch URDF limits off with include: {joint_limits: false}")
                    : std::string());
    return r;
  }
  return r;
}

}  // namespace hamilton
