#include "hamilton/contact_scheme.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hamilton/errors.hpp"
#include "hamilton/unilateral_guard.hpp"
#include "non_negative_least_squares.hpp"
#include "saddle_point_system.hpp"

namespace hamilton {

namespace {
constexpr double kEps = std::numeric_limits<double>::epsilon();
// A touching row approaches when its gap closes faster than this (m/s):
// above the round-off of a velocity at rest (1e-11 measured on the
// Panda's fingers), far below any real impact.
constexpr double kApproachTolerance = 1e-9;
// A row in contact is dependent on the rows taken when its effective inverse
// mass given them is below this fraction of a free body's (impact_law.hpp):
// its gradient's part outside their span under about 3e-5 relative. Looser
// than an impact's round-off test: W comes out of a Schur complement whose
// conditioning leaves 2.5e-13 on a spinning box's two stuck corners.
constexpr double kDependentRow = 1e-9;
// Systems with fewer coordinates than this (a box, the cradle's balls) keep
// the dense impact law: it costs them little, and its Cholesky and LDLT
// leave the velocities of resting bodies at a smaller round-off (5e-13
// against 2e-12 m/s for a box on four corners) than a sparse LU of the
// saddle-point matrix.
constexpr int kSparseImpactLawMinimum = 36;
// A split of dependent contacts' forces (ContactScheme::pushing_split)
// reproduces the step's when its residual is below this fraction of the
// forces: the multipliers' precision (Newton converges them to 1e-9).
constexpr double kPullTolerance = 1e-9;

// A row the impact law holds: in contact, or a tangent sticking (a sliding
// tangent is a friction force, not a row).
bool holds(UnilateralMode mode) {
  return mode == UnilateralMode::Active || mode == UnilateralMode::Held;
}
}  // namespace

ContactScheme::ContactScheme(const System& system, const HamiltonOptions& options,
                             ContactOptions contact)
    : system_(system), step_(system, options), friction_(system), options_(contact) {
  if (!friction_.empty() && options.placement != ConstraintPlacement::EndPoint)
    throw ModelError("Coulomb friction needs the constraints at the step end (scheme endpoint)");
  for (std::size_t c = 0; c < system.unilateral_constraints().size(); ++c) {
    const Constraint* con = system.unilateral_constraints()[c].get();
    for (int r = 0; r < con->rows(); ++r) {
      scale_.push_back(con->gap_scale(r));
      restitution_.push_back(con->restitution(r));
    }
  }
}

ContactScheme::~ContactScheme() = default;

std::string ContactScheme::description() const {
  return step_.description() + ", " + std::to_string(scale_.size()) +
         " unilateral rows (active set at step ends, impacts located in the step; on the "
         "augmented step: the reduced one has no unilateral rows to switch)";
}

double ContactScheme::gap_m(int row, const Vector& phi) const {
  return phi[row] * scale_[static_cast<std::size_t>(row)];
}

void ContactScheme::compute_gaps(const State& s, Vector& phi) const { system_.gaps(s.q, s.t, phi); }

Matrix ContactScheme::unilateral_jacobian(const State& s) const {
  const auto& list = system_.unilateral_constraints();
  Matrix J = Matrix::Zero(system_.unilateral_row_count(), system_.coordinate_count());
  for (std::size_t c = 0; c < list.size(); ++c) {
    const Constraint& con = *list[c];
    Vector q(con.local_size());
    Matrix G(con.rows(), con.local_size());
    gather(con, s.q, q);
    con.jacobian(q, s.t, G);
    const int offset = system_.unilateral_row_offset(c);
    for (int j = 0; j < con.local_size(); ++j)
      J.block(offset, con.dofs()[static_cast<std::size_t>(j)], con.rows(), 1) += G.col(j);
  }
  return J;
}

Matrix ContactScheme::kept_bilateral_rows(const State& s) const {
  const int m = system_.constraint_count();
  Matrix Gb(m, system_.coordinate_count());
  system_.constraint_jacobian(s.q, s.t, Gb);
  int k = 0;
  for (int r = 0; r < m; ++r) k += kept_bilateral_[static_cast<std::size_t>(r)] ? 1 : 0;
  Matrix H(k, Gb.cols());
  for (int r = 0, i = 0; r < m; ++r)
    if (kept_bilateral_[static_cast<std::size_t>(r)]) H.row(i++) = Gb.row(r);
  return H;
}

Matrix ContactScheme::held_rows(const State& s, const Matrix& unilateral, int except) const {
  const Matrix Hb = kept_bilateral_rows(s);
  // Held unilateral rows, but not the row `except` (the one whose jump is
  // asked for).
  auto held = [&](int r) { return r != except && holds(step_.unilateral_mode(r)); };
  int k = static_cast<int>(Hb.rows());
  for (int r = 0; r < unilateral.rows(); ++r) k += held(r) ? 1 : 0;
  Matrix H(k, Hb.cols());
  H.topRows(Hb.rows()) = Hb;
  int i = static_cast<int>(Hb.rows());
  for (int r = 0; r < unilateral.rows(); ++r)
    if (held(r)) H.row(i++) = unilateral.row(r);
  return H;
}

ImpactLaw ContactScheme::impact_law(const State& s, const Matrix& Gu) {
  if (!saddle_) return ImpactLaw(mass_, held_rows(s, Gu));
  const int m = system_.constraint_count();
  bool independent = true;
  for (int r = 0; r < static_cast<int>(scale_.size()); ++r) {
    const UnilateralMode mode = step_.unilateral_mode(r);
    const bool held = holds(mode);
    saddle_->set_held(m + r, held);
    if (held && (selected_.empty() || selected_[static_cast<std::size_t>(r)] != mode))
      independent = false;  // held since the selection (a contact come to rest)
  }
  if (independent) {
    saddle_->set_configuration(s.q, s.t);
    if (saddle_->factorize() == FactorStatus::Ok) return ImpactLaw(mass_, *saddle_);
  }
  return ImpactLaw(mass_, held_rows(s, Gu));
}

void ContactScheme::compute_rates(const State& s, Vector& rate) {
  // The rates of v's part tangent to the held rows: the endpoint step's
  // velocity defect is no approach (docs/theory.md, the impact law).
  const Matrix Gu = unilateral_jacobian(s);
  rate = Gu * impact_law(s, Gu).tangential(s.v);
}

void ContactScheme::imply_touching_gaps(const State& s, const Matrix& Gu) {
  // An inactive gap at zero whose rate the gaps taken fix (a box's fourth
  // corner when the other three rest) can neither press in nor open: it is
  // in contact, implied, and its force is among those a split may load.
  const int u = system_.unilateral_row_count();
  Vector phi(u);
  compute_gaps(s, phi);
  bool implied = false;
  const ImpactLaw law(mass_, held_rows(s, Gu));
  for (int r = 0; r < u; ++r) {
    if (!is_gap(r) || step_.unilateral_mode(r) != UnilateralMode::Inactive ||
        std::abs(gap_m(r, phi)) > options_.touch_tolerance ||
        !law.fixes(Gu.row(r).transpose(), kDependentRow))
      continue;
    step_.set_unilateral_mode(r, UnilateralMode::Implied);
    implied = true;
  }
  if (!implied || friction_.empty()) return;
  // Their tangents stick (follow_gaps) and are examined with the others.
  friction_.follow_gaps(step_);
  for (int r = 0; r < u; ++r)
    if (!is_gap(r) && step_.unilateral_mode(r) == UnilateralMode::Held)
      step_.set_unilateral_mode(r, UnilateralMode::Implied);
}

void ContactScheme::select_independent_rows(const State& s) {
  const int u = system_.unilateral_row_count();
  auto in_contact = [&](int r) {
    const UnilateralMode mode = step_.unilateral_mode(r);
    return holds(mode) || mode == UnilateralMode::Implied;
  };
  int count = 0;
  for (int r = 0; r < u; ++r) count += in_contact(r) ? 1 : 0;
  // Nothing in contact, or the rows as the last selection left them (a
  // resting contact step after step): the choice stands.
  bool unchanged = selected_.size() == static_cast<std::size_t>(u);
  for (int r = 0; r < u && unchanged; ++r)
    unchanged = selected_[static_cast<std::size_t>(r)] == step_.unilateral_mode(r);
  if (count == 0 || unchanged) return;
  // Greedy in a fixed order, gaps first (the normal forces friction needs),
  // then tangents, each in row order: a row is solved for unless the rows
  // already chosen (and the bilateral ones) fix it, W at round-off
  // (impact_law.hpp).
  // The gaps of the last pushing split (gap_priority_) come first.
  const Matrix Gu = unilateral_jacobian(s);
  for (int r = 0; r < u; ++r)
    if (in_contact(r)) step_.set_unilateral_mode(r, UnilateralMode::Implied);
  std::vector<int> order = gap_priority_;
  for (int r = 0; r < u; ++r)
    if (std::find(order.begin(), order.end(), r) == order.end()) order.push_back(r);
  for (int pass = 0; pass < 2; ++pass) {
    for (int r : order) {
      if (is_gap(r) != (pass == 0) || step_.unilateral_mode(r) != UnilateralMode::Implied) continue;
      const ImpactLaw law(mass_, held_rows(s, Gu));
      if (!law.fixes(Gu.row(r).transpose(), kDependentRow))
        step_.set_unilateral_mode(r, is_gap(r) ? UnilateralMode::Active : UnilateralMode::Held);
    }
    if (pass == 0) imply_touching_gaps(s, Gu);
  }
  selected_.resize(static_cast<std::size_t>(u));
  for (int r = 0; r < u; ++r) selected_[static_cast<std::size_t>(r)] = step_.unilateral_mode(r);
}

bool ContactScheme::pushing_split(const State& s, std::vector<int>& support) const {
  // The gaps in contact C (taken or implied) and the contact forces f0 =
  // -lambda the step gave them (zero on the implied ones). Another split f
  // acts the same when G_C^T (f - f0) is a reaction of the bilateral rows,
  // that is when P_b M^-1 G_C^T (f - f0) = 0 (P_b the M-orthogonal projector
  // onto their velocity space): in M's norm, A f = A f0 with A = U P_b M^-1
  // G_C^T (M = U^T U). A pushing split is f >= 0 with A f = A f0.
  const int u = system_.unilateral_row_count();
  std::vector<int> rows;
  for (int r = 0; r < u; ++r) {
    const UnilateralMode mode = step_.unilateral_mode(r);
    if (is_gap(r) && (mode == UnilateralMode::Active || mode == UnilateralMode::Implied))
      rows.push_back(r);
  }
  const Matrix Gu = unilateral_jacobian(s);
  const ImpactLaw bilateral(mass_, kept_bilateral_rows(s));
  const int k = static_cast<int>(rows.size());
  Matrix A(system_.coordinate_count(), k);
  Vector f0(k), norm(k);
  for (int c = 0; c < k; ++c) {
    const int r = rows[static_cast<std::size_t>(c)];
    const Vector x = bilateral.tangential(mass_.llt.solve(Gu.row(r).transpose()));
    A.col(c) = mass_.llt.matrixU() * x;
    norm[c] = A.col(c).norm();
    if (norm[c] > 0.0) A.col(c) /= norm[c];  // unit columns: f scaled by |A_c|
    f0[c] = -step_.unilateral_lambda()[r] * norm[c];
  }
  const Vector b = A * f0;
  // A pull below the multipliers' own precision (Newton's 1e-9 relative) is
  // no pull.
  const double scale = f0.cwiseAbs().sum();
  const Vector f = non_negative_least_squares(A, b, 1e-12 * scale);
  if (!((A * f - b).norm() <= kPullTolerance * scale)) return false;
  support.clear();
  for (int c = 0; c < k; ++c)
    if (f[c] > 0.0) support.push_back(rows[static_cast<std::size_t>(c)]);
  return true;
}

void ContactScheme::initialize(const State& s0) {
  check_unilateral_start(system_, s0, options_.touch_tolerance);
  step_.initialize(s0);
  mass_ = FactoredMass(system_.mass_matrix());
  kept_bilateral_.assign(static_cast<std::size_t>(system_.constraint_count()), true);
  for (int r : step_.redundancy().dependent_rows)
    kept_bilateral_[static_cast<std::size_t>(r)] = false;
  std::vector<const Constraint*> unilateral;
  for (const auto& c : system_.unilateral_constraints()) unilateral.push_back(c.get());
  if (system_.coordinate_count() >= kSparseImpactLawMinimum)
    saddle_ = std::make_unique<SaddlePointSystem>(system_, kept_bilateral_, unilateral);
  const int u = system_.unilateral_row_count();
  phi_.resize(u);
  rate_.resize(u);
  compute_gaps(s0, phi_);
  tally_ = ContactTally{};
  selected_.clear();
  gap_priority_.clear();
  tally_.min_gap = std::numeric_limits<double>::infinity();
  for (int r = 0; r < u; ++r)
    if (is_gap(r)) tally_.min_gap = std::min(tally_.min_gap, gap_m(r, phi_));
  // Every row starts inactive: a body resting on a contact presses into it
  // in the first step and is taken into the active set there.
  for (int r = 0; r < u; ++r) step_.set_unilateral_active(r, false);
}

bool ContactScheme::implied_gap_in_contact() const {
  for (int r = 0; r < system_.unilateral_row_count(); ++r)
    if (is_gap(r) && step_.unilateral_mode(r) == UnilateralMode::Implied) return true;
  return false;
}

bool ContactScheme::penetrates(int row, const Vector& phi) const {
  return is_gap(row) && !step_.unilateral_active(row) &&
         gap_m(row, phi) < -options_.touch_tolerance;
}

bool ContactScheme::ends_penetrating() {
  compute_gaps(step_.state(), phi_);
  for (int row = 0; row < system_.unilateral_row_count(); ++row)
    if (penetrates(row, phi_)) return true;
  return false;
}

int ContactScheme::hardest_pull(double h, const State& start) const {
  // Release the row that pulls hardest, one at a time. The row's force is
  // -G^T lambda (the step's sign convention): it pushes the gap open for
  // lambda < 0 and would pull it shut for lambda > 0.
  const int u = system_.unilateral_row_count();
  const Vector& lambda = step_.unilateral_lambda();
  auto releasable = [&](int row) {
    return is_gap(row) && step_.unilateral_active(row) && !held_[static_cast<std::size_t>(row)];
  };
  bool pulls = false;
  for (int row = 0; row < u && !pulls; ++row) pulls = releasable(row) && lambda[row] > 0.0;
  if (!pulls) return -1;
  // The step's multipliers also carry the impulse that flips the held rows'
  // velocity defect w (v2 = 2 dq/h - v1 mirrors it: M (v2 - v1) holds
  // -2 M w = -2 H^T nu, so lambda holds 2 nu / h), which alternates in sign
  // from step to step and grows as 1/h on a short sub-step after an impact.
  // A row is released when the rest, the force the motion itself needs,
  // pulls (docs/theory.md, active set at step ends).
  const Matrix Gu = unilateral_jacobian(start);
  const ImpactLaw law(mass_, held_rows(start, Gu));
  const Vector nu = law.defect_impulse(start.v);
  int i = 0;  // nu's rows: the kept bilateral ones, then the held unilateral ones
  for (bool kept : kept_bilateral_) i += kept ? 1 : 0;
  int worst = -1;
  double most = 0.0;
  for (int row = 0; row < u; ++row) {
    if (!holds(step_.unilateral_mode(row))) continue;
    const double own = lambda[row] - 2.0 * nu[i++] / h;
    if (releasable(row) && lambda[row] > 0.0 && own > most) {
      most = own;
      worst = row;
    }
  }
  return worst;
}

StepReport ContactScheme::solve_with_active_set(double h, const HamiltonScheme::Checkpoint& start) {
  StepReport total;
  bool rebased = false;
  for (int attempt = 0;; ++attempt) {
    step_.restore(start);
    friction_.follow_gaps(step_);
    select_independent_rows(start.state);
    StepReport r = step_.advance(h);
    total.newton_iterations += r.newton_iterations;
    if (!r.ok()) {
      if (friction_.stick_after_failure(step_, tally_.sticks))
        continue;  // a sliding contact that stops
      r.newton_iterations = total.newton_iterations;
      return r;
    }
    int worst = hardest_pull(h, start.state);
    if (attempt >= options_.max_events_per_step) return total;
    // A step that ends with an inactive row penetrating has an impact inside
    // it, before its end: the releases wait for the step to that instant and
    // the impulse there, taken with these rows held (a release now would let
    // the impulse drive the row straight back in).
    if (worst >= 0 && ends_penetrating()) return total;
    // With dependent gaps (implied ones in contact) the forces found are one
    // split of an indeterminate set: a row pulls in it, but maybe not in all.
    // Where a split with every contact pushing exists nothing is released;
    // the gaps it loads are taken first and the step solved again (once),
    // so that the multipliers reported are that split's.
    if (worst >= 0 && implied_gap_in_contact()) {
      std::vector<int> support;
      if (pushing_split(step_.state(), support)) {
        const bool taken = std::all_of(support.begin(), support.end(), [&](int row) {
          return step_.unilateral_mode(row) == UnilateralMode::Active;
        });
        if (!taken && !rebased) {
          rebased = true;
          gap_priority_ = support;
          selected_.clear();  // select again, in that order
          continue;
        }
        worst = -1;
      }
    }
    if (worst < 0) {  // the gaps settled: friction's modes (coulomb_friction.hpp)
      if (!friction_.switch_modes(step_, start.state, tally_.slides, tally_.sticks)) return total;
      continue;
    }
    step_.set_unilateral_active(worst, false);
    ++tally_.releases;
  }
}

StepReport ContactScheme::locate_impact(double h, const HamiltonScheme::Checkpoint& start,
                                        const std::vector<int>& impacting) {
  // f(s): the smallest gap (m) of the rows that penetrate, after a step of
  // size s from the start: f(0) > 0 > f(h). Illinois (regula falsi with the
  // retained end's value halved) keeps the bracket and converges
  // superlinearly; the state kept is the last with f >= 0.
  std::vector<int> rows = impacting;
  auto smallest_gap = [&] {  // of `rows`, in phi_
    double m = std::numeric_limits<double>::infinity();
    for (int r : rows) m = std::min(m, gap_m(r, phi_));
    return m;
  };
  auto f = [&](const State& s) {
    compute_gaps(s, phi_);
    return smallest_gap();
  };
  double a = 0.0, fa = f(start.state);
  double b = h;
  double fb = f(step_.state());
  best_ = start;
  const double q_scale = 1.0 + start.state.q.cwiseAbs().maxCoeff();
  const double root_tolerance = 16.0 * kEps * q_scale;  // m: a gap at round-off
  const double time_scale = std::abs(start.state.t) + std::abs(h);
  StepReport total;
  // One trial: the step of size s from the start; the state is kept as the
  // bracket's left end when its gap is still open.
  double fs = 0.0;
  auto trial = [&](double s) {
    step_.restore(start);
    StepReport r = step_.advance(s);
    total.newton_iterations += r.newton_iterations;
    if (!r.ok()) return r;
    // A row that dips in and is out again by the end (a neighbour's stop the
    // whip swings through) is found at a trial inside: its impact is the
    // earlier one, so it joins the rows whose first contact is sought, and
    // the bracket's left end is judged again with it.
    compute_gaps(step_.state(), phi_);  // once: for the rows joining and for f(s)
    bool joined = false;
    for (int row = 0; row < system_.unilateral_row_count(); ++row)
      if (penetrates(row, phi_) && std::find(rows.begin(), rows.end(), row) == rows.end()) {
        rows.push_back(row);
        joined = true;
      }
    fs = smallest_gap();
    if (joined) fa = f(best_.state);
    if (fs >= 0.0) step_.save(best_);
    return r;
  };
  // Starting at the surface and moving away (just after a bounce): the
  // bracket's left end is where the gap has opened, found by halving.
  for (int it = 0; it < 60 && fa <= root_tolerance; ++it) {
    const double s = 0.5 * b;
    if (StepReport r = trial(s); !r.ok()) {
      r.newton_iterations = total.newton_iterations;
      return r;
    }
    (fs < 0.0 ? b : a) = s;
    (fs < 0.0 ? fb : fa) = fs;
  }
  int side = 0;
  for (int it = 0; it < 200; ++it) {
    if (fa <= root_tolerance || (b - a) <= 4.0 * kEps * time_scale) break;
    double s = (a * fb - b * fa) / (fb - fa);
    if (!(s > a && s < b)) s = 0.5 * (a + b);
    if (StepReport r = trial(s); !r.ok()) {
      r.newton_iterations = total.newton_iterations;
      return r;
    }
    if (fs >= 0.0) {
      a = s;
      fa = fs;
      if (side == 1) fb *= 0.5;
      side = 1;
    } else {
      b = s;
      fb = fs;
      if (side == -1) fa *= 0.5;
      side = -1;
    }
  }
  // The sub-step to the impact may be far shorter than the step: its mean
  // acceleration (v2 - v1)/s is dominated by the mirrored velocity defect
  // (-2 w / s: 1.1e7 against 2e4 after a 1.8 us sub-step of the whipping
  // chain) and would send the next predictor far outside Newton's reach.
  // The rest of the step predicts from the means the step started with.
  best_.accel = start.accel;
  best_.midpoint = start.midpoint;
  best_.before = start.before;
  step_.restore(best_);
  return total;
}

void ContactScheme::apply_impulse(const ImpactLaw& law, const Vector& v_tangential, int row,
                                  const Vector& gradient, double e) {
  const ImpactEvent ev = velocity_jump(law, v_tangential, row, gradient, e);
  ++tally_.impacts;
  tally_.impact_loss += ev.kinetic_before - ev.kinetic_after;
  step_.add_dissipation(ev.kinetic_before - ev.kinetic_after);  // the energy account's share
  if (tally_.events.size() < ContactTally::kMaxEvents) tally_.events.push_back(ev);
}

void ContactScheme::record_start_modes() {
  start_modes_.resize(scale_.size());
  for (std::size_t r = 0; r < scale_.size(); ++r)
    start_modes_[r] = step_.unilateral_mode(static_cast<int>(r));
  if (friction_.empty()) return;
  const State& s = step_.state();
  start_slip_ = (unilateral_jacobian(s) * s.v).cwiseAbs();
}

void ContactScheme::stop_held_tangents() {
  // A contact that starts sticking holds g_t(q2) = g_t(q1), so the endpoint
  // step mirrors its tangential velocity (v2 = 2 dq/h - v1: -v1 along the
  // tangents) instead of stopping it. The stop takes that velocity: v is
  // projected M-orthogonally onto the held rows' velocity space {H v = 0},
  // which never adds kinetic energy, and the loss is friction's work
  // (docs/theory.md, Coulomb friction). All held rows at once: with several
  // stuck contacts on one body the mirrored velocity lies in their shared
  // defect, which an impulse on one row with the others held cannot reach.
  // Only for a contact that began sticking in this step while it slipped:
  // one that stuck all along, or started rolling (a sphere), moves smoothly,
  // its velocity the step's own, and keeps its exact energy.
  if (friction_.empty()) return;
  const State& s = step_.state();
  const Matrix Gu = unilateral_jacobian(s);
  bool stop = false;
  for (int r = 0; r < static_cast<int>(scale_.size()) && !stop; ++r) {
    const auto i = static_cast<std::size_t>(r);
    stop = !is_gap(r) && step_.unilateral_mode(r) == UnilateralMode::Held &&
           start_modes_[i] != UnilateralMode::Held && start_modes_[i] != UnilateralMode::Implied &&
           start_slip_[i] > kApproachTolerance && std::abs(Gu.row(r).dot(s.v)) > kApproachTolerance;
  }
  if (!stop) return;
  const Vector v_plus = impact_law(s, Gu).tangential(s.v);
  const double loss = system_.kinetic_energy(s.v) - system_.kinetic_energy(v_plus);
  tally_.friction_work += loss;
  step_.add_dissipation(loss);
  step_.set_velocity(v_plus);
}

ImpactEvent ContactScheme::velocity_jump(const ImpactLaw& law, const Vector& v_tangential, int row,
                                         const Vector& gradient, double e) {
  const State& s = step_.state();
  const ImpactJump jump = law.jump(s.v, v_tangential, gradient, e);
  ImpactEvent ev;
  ev.time = s.t;
  ev.row = row;
  ev.approach_speed = -jump.approach * scale_[static_cast<std::size_t>(row)];
  ev.restitution = e;
  ev.kinetic_before = system_.kinetic_energy(s.v);
  ev.kinetic_after = system_.kinetic_energy(jump.v_plus);
  ev.predicted_loss = jump.loss;
  step_.set_velocity(jump.v_plus);
  return ev;
}

void ContactScheme::resolve_impacts() {
  // Sequential impulses: the touching row that approaches fastest first,
  // until none approaches (Newton's cradle: one ball in, one ball out).
  const int u = system_.unilateral_row_count();
  for (int event = 0; event < options_.max_events_per_step; ++event) {
    const State& s = step_.state();
    compute_gaps(s, phi_);
    bool touching = false;
    for (int r = 0; r < u && !touching; ++r)
      touching =
          is_gap(r) && !step_.unilateral_active(r) && gap_m(r, phi_) <= options_.touch_tolerance;
    if (!touching) return;
    const Matrix Gu = unilateral_jacobian(s);
    const ImpactLaw law = impact_law(s, Gu);
    const Vector v_tangential = law.tangential(s.v);
    rate_ = Gu * v_tangential;
    int hit = -1;
    double fastest = -kApproachTolerance;
    for (int r = 0; r < u; ++r) {
      if (!is_gap(r) || step_.unilateral_active(r) || gap_m(r, phi_) > options_.touch_tolerance)
        continue;
      const double speed = rate_[r] * scale_[static_cast<std::size_t>(r)];
      if (speed < fastest) {
        fastest = speed;
        hit = r;
      }
    }
    if (hit < 0) return;
    // Slower than the rest speed, or plastic: the bodies stay in contact.
    const double e = restitution_[static_cast<std::size_t>(hit)];
    const bool rest = -fastest < options_.rest_speed || e == 0.0;
    apply_impulse(law, v_tangential, hit, Gu.row(hit).transpose(), rest ? 0.0 : e);
    if (rest) {
      if (!tally_.events.empty()) tally_.events.back().came_to_rest = true;
      ++tally_.rests;
      step_.set_unilateral_active(hit, true);
    }
  }
}

StepReport ContactScheme::advance(double h) {
  const double t_end = step_.state().t + h;
  const int u = system_.unilateral_row_count();
  held_.assign(static_cast<std::size_t>(u), 0);
  friction_.begin_step();
  record_start_modes();
  StepReport total;
  for (int event = 0;; ++event) {
    if (event > options_.max_events_per_step) {
      total.status = StepStatus::NotConverged;
      total.reason = "more than " + std::to_string(options_.max_events_per_step) +
                     " impacts and contact changes in one step";
      return total;
    }
    resolve_impacts();
    const double rest = t_end - step_.state().t;
    if (!(std::abs(rest) > 4.0 * kEps * std::abs(t_end))) break;
    step_.save(start_);
    StepReport r = solve_with_active_set(rest, start_);
    total.newton_iterations += r.newton_iterations;
    if (!r.ok()) {
      r.newton_iterations = total.newton_iterations;
      return r;
    }
    // Inactive rows that end the step penetrating: touching at its start
    // (pressing in: they join the active set) or not (an impact inside).
    compute_gaps(step_.state(), phi_);
    Vector phi_start(u);
    compute_gaps(start_.state, phi_start);
    // The rates at the start (a dense impact law on every held row) only
    // when a row ends penetrating: most steps end with none.
    Vector rate_start;
    std::vector<int> pressing, impacting;
    for (int row = 0; row < u; ++row) {
      if (!penetrates(row, phi_)) continue;
      if (rate_start.size() == 0) {
        rate_start.resize(u);
        compute_rates(start_.state, rate_start);
      }
      // Touching and not moving apart: pressing in. Moving apart (just after
      // a bounce): it leaves and comes back inside the step, an impact.
      const bool touching = gap_m(row, phi_start) <= options_.touch_tolerance;
      const bool separating =
          rate_start[row] * scale_[static_cast<std::size_t>(row)] > kApproachTolerance;
      (touching && !separating ? pressing : impacting).push_back(row);
    }
    if (pressing.empty() && impacting.empty()) {
      tally_.friction_work += friction_.dissipated_work(step_, start_.state);
      stop_held_tangents();
      break;
    }
    if (!impacting.empty()) {
      StepReport l = locate_impact(rest, start_, impacting);
      total.newton_iterations += l.newton_iterations;
      if (!l.ok()) {
        l.newton_iterations = total.newton_iterations;
        return l;
      }
      tally_.friction_work += friction_.dissipated_work(step_, start_.state);
      stop_held_tangents();
      record_start_modes();
      continue;  // the impact is resolved at the top, then the rest of the step
    }
    step_.restore(start_);
    for (int row : pressing) {
      step_.set_unilateral_active(row, true);
      held_[static_cast<std::size_t>(row)] = 1;  // no release in this step: it pressed in
    }
  }
  step_.set_time(t_end);
  compute_gaps(step_.state(), phi_);
  for (int r = 0; r < u; ++r)
    if (is_gap(r)) tally_.min_gap = std::min(tally_.min_gap, gap_m(r, phi_));
  return total;
}

}  // namespace hamilton
