#include "hamilton/initial_conditions.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "hamilton/errors.hpp"

namespace hamilton {

namespace {

double max_abs(const Vector& x) { return x.size() ? x.cwiseAbs().maxCoeff() : 0.0; }

// Minimum-norm correction dx (in the metric W^-1) of the coordinates in
// `allowed` such that A dx = b; redundant rows are tolerated.
Vector min_norm_correction(const Matrix& A, const Vector& b, const Matrix& Minv,
                           const std::vector<int>& allowed) {
  const Index k = static_cast<Index>(allowed.size());
  Matrix As(A.rows(), k), Ws(k, k);
  for (Index j = 0; j < k; ++j) {
    As.col(j) = A.col(allowed[static_cast<std::size_t>(j)]);
    for (Index i = 0; i < k; ++i)
      Ws(i, j) = Minv(allowed[static_cast<std::size_t>(i)], allowed[static_cast<std::size_t>(j)]);
  }
  const Matrix S = As * Ws * As.transpose();
  const Vector y = S.completeOrthogonalDecomposition().solve(b);
  const Vector dxs = Ws * As.transpose() * y;
  Vector dx = Vector::Zero(A.cols());
  for (Index j = 0; j < k; ++j) dx[allowed[static_cast<std::size_t>(j)]] = dxs[j];
  return dx;
}

std::vector<int> allowed_set(const std::vector<bool>& free, int n) {
  std::vector<int> out;
  for (int i = 0; i < n; ++i)
    if (!free.empty() && free[static_cast<std::size_t>(i)]) out.push_back(i);
  if (out.empty())
    for (int i = 0; i < n; ++i) out.push_back(i);
  return out;
}

Matrix inverse_mass(const System& system) {
  const Matrix M = system.mass_matrix();
  Eigen::LDLT<Matrix> ldlt(M);
  if (ldlt.info() != Eigen::Success || ldlt.vectorD().minCoeff() <= 0.0)
    throw ModelError("the mass matrix is singular: a body has a zero mass or inertia");
  return ldlt.solve(Matrix::Identity(M.rows(), M.cols()));
}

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

  const Matrix Minv = inverse_mass(system);
  const Vector q_given = s.q;
  const Vector v_given = s.v;
  const auto pos_allowed = allowed_set(init.position_free, n);
  const auto vel_allowed = allowed_set(init.velocity_free, n);

  // Positions: Gauss-Newton on g(q) = 0 with minimum-norm steps.
  Vector g(m);
  Matrix G(m, n);
  system.constraints(s.q, s.t, g);
  // Scale of the residual test: the terms of the rows, like the step's test.
  auto row_scale = [&](const Vector& q) {
    system.constraint_jacobian(q, s.t, G);
    return (G.cwiseAbs() * q.cwiseAbs()).maxCoeff() + 1.0;
  };
  bool all_given = init.position_free.empty() ||
                   std::find(init.position_free.begin(), init.position_free.end(), true) ==
                       init.position_free.end();
  report.position_residual_before = all_given ? max_abs(g) : 0.0;
  for (int it = 0; it < 100 && max_abs(g) > tolerance * row_scale(s.q); ++it) {
    s.q += min_norm_correction(G, -g, Minv, pos_allowed);
    system.constraints(s.q, s.t, g);
    report.iterations = it + 1;
    if (!s.q.allFinite()) break;
  }
  if (!(max_abs(g) <= tolerance * row_scale(s.q)) || !s.q.allFinite()) {
    std::ostringstream msg;
    msg << "initial conditions: the position constraints cannot be satisfied; worst is "
        << worst_constraint(system, g) << " with residual " << max_abs(g);
    throw ModelError(msg.str());
  }

  // Velocities: one linear solve of G dv = -(G v + g_t).
  system.constraint_jacobian(s.q, s.t, G);
  Vector g_t(m);
  system.constraint_time_derivative(s.q, s.t, g_t);
  const Vector gv = G * s.v + g_t;
  bool all_v_given = init.velocity_free.empty() ||
                     std::find(init.velocity_free.begin(), init.velocity_free.end(), true) ==
                         init.velocity_free.end();
  report.velocity_residual_before = all_v_given ? max_abs(gv) : 0.0;
  s.v += min_norm_correction(G, -gv, Minv, vel_allowed);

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

VelocityProjector::VelocityProjector(const System& system)
    : system_(system), Minv_(inverse_mass(system)) {}

Vector VelocityProjector::project(const State& s) const {
  const int n = system_.coordinate_count();
  const int m = system_.constraint_count();
  if (m == 0) return s.v;
  Matrix G(m, n);
  system_.constraint_jacobian(s.q, s.t, G);
  Vector g_t(m);
  system_.constraint_time_derivative(s.q, s.t, g_t);
  std::vector<int> all(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) all[static_cast<std::size_t>(i)] = i;
  return s.v + min_norm_correction(G, -(G * s.v + g_t), Minv_, all);
}

}  // namespace hamilton
