#include "hamilton/discrete_gradient.hpp"

#include <cmath>
#include <limits>

namespace hamilton {

namespace {

// cbrt(eps): below this step relative to f's length the midpoint rule is
// exact to round-off (see the header).
const double kRelativeStep = std::cbrt(std::numeric_limits<double>::epsilon());

// |dq|^2, and whether it is too small for the correction.
struct StepSize {
  double squared_norm;
  bool midpoint;
};

StepSize step_size(const VectorView& q1, const VectorView& q2, double length) {
  const double dq2 = (q2 - q1).squaredNorm();
  const double limit = kRelativeStep * length;
  return {dq2, dq2 == 0.0 || dq2 <= limit * limit};
}

// r = (f2 - f1 - g(qm) . dq) / |dq|^2.
double correction(const VectorView& q1, const VectorView& q2, double f1, double f2,
                  const VectorView& grad_m, double dq2) {
  return (f2 - f1 - grad_m.dot(q2 - q1)) / dq2;
}

}  // namespace

bool gonzalez_uses_midpoint(const VectorView& q1, const VectorView& q2, double length) {
  return step_size(q1, q2, length).midpoint;
}

void gonzalez_discrete_gradient(const VectorView& q1, const VectorView& q2, double length,
                                double f1, double f2, const VectorView& grad_m, VectorOut dG) {
  const StepSize s = step_size(q1, q2, length);
  if (s.midpoint) {
    dG = grad_m;
    return;
  }
  const double r = correction(q1, q2, f1, f2, grad_m, s.squared_norm);
  dG = grad_m + r * (q2 - q1);
}

void gonzalez_discrete_gradient_derivative(const VectorView& q1, const VectorView& q2,
                                           double length, double f1, double f2,
                                           const VectorView& grad_m, const VectorView& grad_2,
                                           const MatrixView& hess_m, MatrixOut J) {
  const StepSize s = step_size(q1, q2, length);
  J = 0.5 * hess_m;
  if (s.midpoint) return;
  const double D = s.squared_norm;
  const double r = correction(q1, q2, f1, f2, grad_m, D);
  // Column by column, J(:, j) += dq w_j and J(j, j) += r, so that w needs no
  // storage: w_j = (g2_j - gm_j - (H dq)_j / 2 - 2 r dq_j) / D, where
  // (H dq)_j = H(:, j) . dq because H is symmetric.
  for (Index j = 0; j < q1.size(); ++j) {
    const double Hdq_j = hess_m.col(j).dot(q2 - q1);
    const double dq_j = q2[j] - q1[j];
    const double w_j = (grad_2[j] - grad_m[j] - 0.5 * Hdq_j - 2.0 * r * dq_j) / D;
    J.col(j) += w_j * (q2 - q1);
    J(j, j) += r;
  }
}

}  // namespace hamilton
