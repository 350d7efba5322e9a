#include "hamilton/constraint.hpp"

#include <stdexcept>

namespace hamilton {

std::string Constraint::row_label(int r) const { return "row " + std::to_string(r); }

namespace {
// The midpoint of two local vectors, on the stack for up to two rigid bodies
// (the hot path allocates nothing), on the heap beyond.
using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 24, 1>;
template <class F>
void with_midpoint(const VectorView& q1, const VectorView& q2, F&& f) {
  if (q1.size() <= 24) {
    const SmallVector qm = 0.5 * (q1 + q2);
    f(Eigen::Ref<const Vector>(Eigen::Map<const Vector>(qm.data(), qm.size())));
  } else {
    const Vector qm = 0.5 * (q1 + q2);
    f(VectorView(qm));
  }
}
}  // namespace

void Constraint::discrete_gradient(const VectorView& q1, const VectorView& q2, double t,
                                   MatrixOut Gd) const {
  // Exact for quadratic g: g(q2) - g(q1) = G((q1 + q2) / 2) (q2 - q1).
  with_midpoint(q1, q2, [&](const VectorView& qm) { jacobian(qm, t, Gd); });
}

void Constraint::discrete_gradient_derivative(const VectorView& q1, const VectorView& q2, double t,
                                              const VectorView& mu, MatrixOut H) const {
  with_midpoint(q1, q2, [&](const VectorView& qm) { hessian_contract(qm, t, mu, H); });
  H *= 0.5;
}

void Constraint::add_discrete_gradient_derivative_times(const VectorView& q1, const VectorView& q2,
                                                        double t, const VectorView& mu,
                                                        const MatrixView& X, MatrixOut Y) const {
  Matrix H(local_size(), local_size());
  discrete_gradient_derivative(q1, q2, t, mu, H);
  Y.noalias() += H * X;
}

void Constraint::time_derivative(const VectorView&, double, VectorOut g_t) const { g_t.setZero(); }

void Constraint::acceleration_bias(const VectorView& q, const VectorView& v, double t,
                                   VectorOut bias) const {
  // Scleronomic default: bias_r = v^T H_r v, one Hessian per row.
  Vector mu = Vector::Zero(rows());
  Matrix H(local_size(), local_size());
  for (int r = 0; r < rows(); ++r) {
    mu.setZero();
    mu[r] = 1.0;
    hessian_contract(q, t, mu, H);
    bias[r] = v.dot(H * v);
  }
}

}  // namespace hamilton

namespace hamilton {

double Constraint::step_work(const VectorView& q1, const VectorView& q2, double t1, double h,
                             const VectorView& lm, VectorOut scratch) const {
  // -lm . Gd dq with Gd dq = g(q2, tm) - g(q1, tm), the identity the step's
  // discrete gradient (evaluated at tm) satisfies.
  const int r = rows();
  const double tm = t1 + 0.5 * h;
  auto g1 = scratch.head(r), g2 = scratch.segment(r, r);
  evaluate(q1, tm, g1);
  evaluate(q2, tm, g2);
  return -lm.dot(g2 - g1);
}

void Constraint::rolling_slip(const VectorView&, const VectorView&, VectorOut, MatrixOut) const {
  throw std::logic_error("Constraint::rolling_slip: '" + name() + "' does not roll");
}

}  // namespace hamilton
