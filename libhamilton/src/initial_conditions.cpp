#include "hamilton/initial_conditions.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "hamilton/errors.hpp"
#include "hamilton/redundancy.hpp"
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
  Correction(const System& system, const std::vector<bool>& active, const std::vector<bool>& free)
      : kkt_(system, active), n_(system.coordinate_count()) {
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
    Gs_.resize(system.constraint_count(), k);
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

std::string worst_constraint(const System& system, const Vector& g) {
  Index r = 0;
  g.cwiseAbs().maxCoeff(&r);
  const EquationOrigin o = system.constraint_origin(static_cast<int>(r));
  return "joint '" + o.component + "' (" + o.equation + ")";
}

}  // namespace

ConsistencyReport make_consistent(const System& system, InitialState& init,
                                  InconsistentPolicy policy, double tolerance) {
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
  if (m == 0) return report;

  const Vector q_given = s.q;
  const Vector v_given = s.v;
  const std::vector<bool> active = active_rows(system, s);
  Vector dx(n);

  // Positions: Gauss-Newton on g(q) = 0 with minimum-norm (M-weighted) steps.
  Vector g(m);
  system.constraints(s.q, s.t, g);
  bool all_given = init.position_free.empty() ||
                   std::find(init.position_free.begin(), init.position_free.end(), true) ==
                       init.position_free.end();
  report.position_residual_before = all_given ? max_abs(g) : 0.0;
  Correction positions(system, active, init.position_free);
  bool done = false;
  for (int it = 0; s.q.allFinite(); ++it) {
    positions.kkt().set_configuration(s.q, s.t);
    // Judged against the terms of the rows, like the step's test.
    if ((done = max_abs(g) <= tolerance * (positions.kkt().term_scale(s.q) + 1.0)) || it == 100)
      break;
    // A singular matrix here is a loop that cannot close: reported below by its worst row.
    if (!positions.compute(-g, dx)) break;
    s.q += dx;
    system.constraints(s.q, s.t, g);
    report.iterations = it + 1;
  }
  if (!done || !s.q.allFinite()) {
    std::ostringstream msg;
    msg << "initial conditions: the position constraints cannot be satisfied; worst is "
        << worst_constraint(system, g) << " with residual " << max_abs(g);
    throw ModelError(msg.str());
  }

  // Velocities: one linear solve of G dv = -(G v + g_t).
  Correction velocities(system, active, init.velocity_free);
  velocities.kkt().set_configuration(s.q, s.t);
  Vector g_t(m), gv(m);
  system.constraint_time_derivative(s.q, s.t, g_t);
  velocities.kkt().jacobian_times(s.v, gv);
  gv += g_t;
  bool all_v_given = init.velocity_free.empty() ||
                     std::find(init.velocity_free.begin(), init.velocity_free.end(), true) ==
                         init.velocity_free.end();
  report.velocity_residual_before = all_v_given ? max_abs(gv) : 0.0;
  if (!velocities.compute(-gv, dx))
    throw ModelError(
        "initial conditions: the velocity constraints cannot be solved: their Jacobian is rank "
        "deficient (or a body has a zero mass)");
  s.v += dx;

  for (int i = 0; i < n; ++i) {
    const bool qf = !init.position_free.empty() && init.position_free[static_cast<std::size_t>(i)];
    const bool vf = !init.velocity_free.empty() && init.velocity_free[static_cast<std::size_t>(i)];
    if (!qf) report.position_moved = std::max(report.position_moved, std::abs(s.q[i] - q_given[i]));
    if (!vf) report.velocity_moved = std::max(report.velocity_moved, std::abs(s.v[i] - v_given[i]));
  }
  // Round-off of an already consistent state is not a move.
  const double q_scale = max_abs(q_given) + 1.0;
  const double v_scale = max_abs(v_given) + 1.0;
  if (report.position_moved <= 1e-14 * q_scale) report.position_moved = 0.0;
  if (report.velocity_moved <= 1e-14 * v_scale) report.velocity_moved = 0.0;
  if (policy == InconsistentPolicy::Refuse && report.moved_given_values()) {
    std::ostringstream msg;
    msg << "initial conditions violate the constraints (position by "
        << report.position_residual_before << ", velocity by " << report.velocity_residual_before
        << ") and projection is refused by the model";
    throw ModelError(msg.str());
  }
  return report;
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
    kkt_ = std::make_unique<SaddlePointSystem>(system_, active_rows(system_, s));
    g_t_.resize(m);
    y_.resize(m);
    dv_.resize(n);
    zero_ = Vector::Zero(n);
  }
  kkt_->set_configuration(s.q, s.t);
  if (kkt_->factorize() != FactorStatus::Ok) {
    // A configuration where the constraints lost rank: no tangent space to project on.
    projected_.setConstant(std::numeric_limits<double>::quiet_NaN());
    return projected_;
  }
  system_.constraint_time_derivative(s.q, s.t, g_t_);
  kkt_->jacobian_times(s.v, residual_);
  residual_ += g_t_;
  kkt_->solve(zero_, -residual_, dv_, y_);
  projected_ += dv_;
  return projected_;
}

}  // namespace hamilton
