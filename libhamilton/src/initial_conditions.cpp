#include "hamilton/initial_conditions.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "hamilton/errors.hpp"
#include "hamilton/redundancy.hpp"
#include "kinematic_loops.hpp"
#include "saddle_point_system.hpp"

namespace hamilton {

namespace {

double max_abs(const Vector& x) { return x.size() ? x.cwiseAbs().maxCoeff() : 0.0; }

// Rows kept: redundant loop rows are left out (their multipliers are zero),
// which keeps the saddle-point matrix regular.
std::vector<bool> active_rows(const System& system, const State& s) {
  std::vector<bool> active(static_cast<std::size_t>(system.constraint_count()), true);
  for (int r : find_redundant_rows(system, s).dependent_rows)
    active[static_cast<std::size_t>(r)] = false;
  return active;
}

// The M-weighted minimum-norm correction dx with G dx = b, G at the
// configuration last set on kkt(). When no coordinate is marked free, all
// move: the sparse saddle-point solve. Otherwise only the few free ones move,
// and the solve is dense in their k columns G_s: dx_s = L (G_s L)^+ b with
// L L^T = W the inverse-mass block of those coordinates, i.e.
// W G_s^T (G_s W G_s^T)^+ b; the pseudo-inverse tolerates the rows they
// cannot change and dependent rows.
class Correction {
 public:
  Correction(const System& system, const std::vector<bool>& active, const std::vector<bool>& free,
             const std::vector<const Constraint*>& held)
      : kkt_(system, active, held), n_(system.coordinate_count()) {
    for (int i = 0; i < n_; ++i)
      if (!free.empty() && free[static_cast<std::size_t>(i)]) free_.push_back(i);
    if (free_.empty()) return;
    const Index k = static_cast<Index>(free_.size());
    Matrix W = Matrix::Zero(k, k);
    for (const auto& body : system.bodies()) {
      const int o = body->offset(), c = body->coordinate_count();
      const Eigen::LDLT<Matrix> ldlt(body->mass_matrix());
      if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 0.0))
        throw ModelError("body '" + body->name() + "' has a singular mass matrix");
      const Matrix inverse = ldlt.solve(Matrix::Identity(c, c));
      for (Index i = 0; i < k; ++i)
        for (Index j = 0; j < k; ++j) {
          const int a = free_[static_cast<std::size_t>(i)] - o,
                    b = free_[static_cast<std::size_t>(j)] - o;
          if (a >= 0 && a < c && b >= 0 && b < c) W(i, j) = inverse(a, b);
        }
    }
    L_ = W.llt().matrixL();
    Gs_.resize(kkt_.rows(), k);
  }
  SaddlePointSystem& kkt() { return kkt_; }

  // False when the saddle-point matrix is singular.
  bool compute(const Vector& b, Vector& dx) {
    if (free_.empty()) {
      if (kkt_.factorize() != FactorStatus::Ok) return false;
      y_.resize(b.size());
      kkt_.solve(Vector::Zero(n_), b, dx, y_);
      return true;
    }
    kkt_.jacobian_columns(free_, Gs_);
    const Vector dxs = L_ * (Gs_ * L_).completeOrthogonalDecomposition().solve(b);
    dx.setZero();
    for (std::size_t j = 0; j < free_.size(); ++j) dx[free_[j]] = dxs[static_cast<Index>(j)];
    return true;
  }

 private:
  SaddlePointSystem kkt_;
  int n_;
  std::vector<int> free_;
  Matrix L_, Gs_;
  Vector y_;
};

std::string worst_constraint(const System& system, const std::vector<const Constraint*>& held,
                             const Vector& g) {
  Index r = 0;
  g.cwiseAbs().maxCoeff(&r);
  if (r >= system.constraint_count()) {
    int row = static_cast<int>(r) - system.constraint_count();
    for (const Constraint* c : held) {
      if (row < c->rows()) return "joint '" + c->name() + "' (" + c->row_label(row) + ")";
      row -= c->rows();
    }
  }
  const EquationOrigin o = system.constraint_origin(static_cast<int>(r));
  return "joint '" + o.component + "' (" + o.equation + ")";
}

// "; the loop of joints 'A', 'B', 'D', 'C' cannot be closed" when the worst
// of the system's rows g lies on a loop (a joint of it, or a body's
// directors): the loop is what failed, not that one row.
std::string loop_clause(const System& system, const Vector& g) {
  Index r = 0;
  g.head(system.constraint_count()).cwiseAbs().maxCoeff(&r);
  std::size_t c = 0;
  while (c + 1 < system.constraints().size() && system.row_offset(c + 1) <= r) ++c;
  const std::string loops = loops_through(system, c);
  return loops.empty() ? "" : "; " + loops + " cannot be closed";
}

// The held rows that join one projection, and their targets for errors.
struct Held {
  std::vector<const Constraint*> rows;
  std::string targets;  // "joint 'a': angle 1 rad, joint 'b': ..."
  int row_count = 0;
};
Held held_in(const std::vector<HeldRow>& held, bool positions) {
  Held out;
  for (const HeldRow& h : held) {
    if (!h.in_projection(positions)) continue;
    out.rows.push_back(h.constraint.get());
    out.row_count += h.constraint->rows();
    out.targets +=
        (out.targets.empty() ? "" : ", ") + (positions ? h.position_target : h.velocity_target);
  }
  return out;
}

// g(q, t) or g_t(q, t) of the system's rows, then of the held ones.
void all_rows(const System& system, const Held& held, const Vector& q, double t, bool rate,
              Vector& out) {
  const int m = system.constraint_count();
  out.resize(m + held.row_count);
  auto head = out.head(m);
  if (rate)
    system.constraint_time_derivative(q, t, head);
  else
    system.constraints(q, t, head);
  int row = m;
  for (const Constraint* c : held.rows) {
    Vector local(c->local_size());
    gather(*c, q, local);
    auto g = out.segment(row, c->rows());
    if (rate)
      c->time_derivative(local, t, g);
    else
      c->evaluate(local, t, g);
    row += c->rows();
  }
}

}  // namespace

ConsistencyReport make_consistent(const System& system, InitialState& init,
                                  InconsistentPolicy policy, double tolerance,
                                  const std::vector<HeldRow>& held) {
  ConsistencyReport report;
  const int n = system.coordinate_count();
  const int m = system.constraint_count();
  State& s = init.state;
  for (int i = 0; i < n; ++i) {
    const bool qf = !init.position_free.empty() && init.position_free[static_cast<std::size_t>(i)];
    const bool vf = !init.velocity_free.empty() && init.velocity_free[static_cast<std::size_t>(i)];
    if (qf) s.q[i] = 0.0;
    if (vf) s.v[i] = 0.0;
  }
  if (s.lambda.size() != m) s.lambda = Vector::Zero(m);
  if (m == 0 && held.empty()) return report;

  const Vector q_given = s.q;
  const Vector v_given = s.v;
  const std::vector<bool> active = active_rows(system, s);
  const Held held_q = held_in(held, true), held_v = held_in(held, false);
  Vector dx(n);

  // Positions: Gauss-Newton on g(q) = 0 with minimum-norm (M-weighted) steps.
  Vector g;
  all_rows(system, held_q, s.q, s.t, false, g);
  bool all_given = init.position_free.empty() ||
                   std::find(init.position_free.begin(), init.position_free.end(), true) ==
                       init.position_free.end();
  report.position_residual_before = all_given ? max_abs(g.head(m)) : 0.0;
  const std::string worst_given_position = g.size() ? worst_constraint(system, held_q.rows, g) : "";
  Correction positions(system, active, init.position_free, held_q.rows);
  bool done = false;
  for (int it = 0; s.q.allFinite(); ++it) {
    positions.kkt().set_configuration(s.q, s.t);
    // Judged against the terms of the rows, like the step's test.
    if ((done = max_abs(g) <= tolerance * (positions.kkt().term_scale(s.q) + 1.0)) || it == 100)
      break;
    // A singular matrix here is a loop that cannot close: reported below by its worst row.
    if (!positions.compute(-g, dx)) break;
    s.q += dx;
    all_rows(system, held_q, s.q, s.t, false, g);
    report.iterations = it + 1;
  }
  if (!done || !s.q.allFinite()) {
    std::ostringstream msg;
    if (!held_q.rows.empty())
      msg << held_q.targets << " cannot be reached: position residual " << max_abs(g) << " ("
          << worst_constraint(system, held_q.rows, g) << ") after " << report.iterations
          << " iterations";
    else
      msg << "initial conditions: the position constraints cannot be satisfied"
          << loop_clause(system, g) << "; worst is " << worst_constraint(system, held_q.rows, g)
          << " with residual " << max_abs(g);
    throw ModelError(msg.str());
  }

  // Velocities: one linear solve of G dv = -(G v + g_t).
  Correction velocities(system, active, init.velocity_free, held_v.rows);
  velocities.kkt().set_configuration(s.q, s.t);
  Vector g_t, gv(m + held_v.row_count);
  all_rows(system, held_v, s.q, s.t, true, g_t);
  velocities.kkt().jacobian_times(s.v, gv);
  gv += g_t;
  bool all_v_given = init.velocity_free.empty() ||
                     std::find(init.velocity_free.begin(), init.velocity_free.end(), true) ==
                         init.velocity_free.end();
  report.velocity_residual_before = all_v_given ? max_abs(gv.head(m)) : 0.0;
  const std::string worst_given_velocity =
      gv.size() ? worst_constraint(system, held_v.rows, gv) : "";
  if (!velocities.compute(-gv, dx)) {
    if (!held_v.rows.empty())
      throw ModelError(held_v.targets +
                       " cannot be set: with the constraints their rate rows are dependent "
                       "(a coordinate the joints already fix, or given twice)");
    throw ModelError(
        "initial conditions: the velocity constraints cannot be solved: their Jacobian is rank "
        "deficient (or a body has a zero mass)");
  }
  s.v += dx;

  int most_q = -1, most_v = -1;
  for (int i = 0; i < n; ++i) {
    const bool qf = !init.position_free.empty() && init.position_free[static_cast<std::size_t>(i)];
    const bool vf = !init.velocity_free.empty() && init.velocity_free[static_cast<std::size_t>(i)];
    if (!qf && std::abs(s.q[i] - q_given[i]) > report.position_moved) {
      report.position_moved = std::abs(s.q[i] - q_given[i]);
      most_q = i;
    }
    if (!vf && std::abs(s.v[i] - v_given[i]) > report.velocity_moved) {
      report.velocity_moved = std::abs(s.v[i] - v_given[i]);
      most_v = i;
    }
  }
  // Round-off of an already consistent state is not a move.
  const double q_scale = max_abs(q_given) + 1.0;
  const double v_scale = max_abs(v_given) + 1.0;
  if (report.position_moved <= 1e-14 * q_scale) report.position_moved = 0.0;
  if (report.velocity_moved <= 1e-14 * v_scale) report.velocity_moved = 0.0;
  if (report.moved_given_values()) {
    const std::vector<std::string> names = system.coordinate_names();
    if (report.position_moved > 0.0) {
      report.most_moved_position = names[static_cast<std::size_t>(most_q)];
      report.worst_row = worst_given_position;
    }
    if (report.velocity_moved > 0.0) {
      report.most_moved_velocity = names[static_cast<std::size_t>(most_v)] + "_dot";
      if (report.worst_row.empty()) report.worst_row = worst_given_velocity;
    }
  }
  if (policy == InconsistentPolicy::Refuse && report.moved_given_values()) {
    std::ostringstream msg;
    msg << "initial conditions violate the constraints (position by "
        << report.position_residual_before << ", velocity by " << report.velocity_residual_before
        << ") and projection is refused by the model";
    throw ModelError(msg.str());
  }
  return report;
}

std::string ConsistencyReport::where_moved() const {
  if (!moved_given_values()) return {};
  std::string out = "; most: ";
  if (!most_moved_position.empty()) out += "'" + most_moved_position + "'";
  if (!most_moved_velocity.empty())
    out += (most_moved_position.empty() ? "'" : ", '") + most_moved_velocity + "'";
  if (!worst_row.empty()) out += "; most violated as given: " + worst_row;
  return out;
}

VelocityProjector::VelocityProjector(const System& system) : system_(system) {}

VelocityProjector::~VelocityProjector() = default;

const Vector& VelocityProjector::project(const State& s) {
  const int n = system_.coordinate_count();
  const int m = system_.constraint_count();
  projected_ = s.v;
  residual_.resize(m);
  if (m == 0) return projected_;
  if (!kkt_) {
    kkt_ = std::make_unique<SaddlePointSystem>(system_, active_rows(system_, s),
                                               std::vector<const Constraint*>{});
    g_t_.resize(m);
    y_.resize(m);
    dv_.resize(n);
    zero_ = Vector::Zero(n);
  }
  kkt_->set_configuration(s.q, s.t);
  // The residual first: it is defined (and reported) where the projection is not.
  system_.constraint_time_derivative(s.q, s.t, g_t_);
  kkt_->jacobian_times(s.v, residual_);
  residual_ += g_t_;
  if (kkt_->factorize() != FactorStatus::Ok) {
    // A configuration where the constraints lost rank: no tangent space to project on.
    projected_.setConstant(std::numeric_limits<double>::quiet_NaN());
    return projected_;
  }
  kkt_->solve(zero_, -residual_, dv_, y_);
  projected_ += dv_;
  return projected_;
}

}  // namespace hamilton
