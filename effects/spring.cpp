#include "spring.hpp"

#include <cmath>

#include "hamilton/errors.hpp"

namespace hamilton {

LinearSpring::LinearSpring(std::string name, PointPair ends, double stiffness, double rest_length)
    : Potential(std::move(name), ends.bodies()),
      ends_(std::move(ends)),
      k_(stiffness),
      L0_(rest_length) {
  if (!(std::isfinite(stiffness) && stiffness >= 0.0))
    throw ModelError("effect '" + this->name() + "': stiffness must be >= 0 (N/m)");
  if (!(std::isfinite(rest_length) && rest_length >= 0.0))
    throw ModelError("effect '" + this->name() + "': rest length must be >= 0 (m)");
}

double LinearSpring::energy(const VectorView& q) const {
  const double stretch = length(q) - L0_;
  return 0.5 * k_ * stretch * stretch;
}

void LinearSpring::gradient(const VectorView& q, VectorOut dV) const {
  // dV/dq = k (l - L0)/l C^T d.
  const Vector3 d = ends_.separation(q);
  const double l = d.norm();
  const double a = l > 0.0 ? k_ * (1.0 - L0_ / l) : (L0_ == 0.0 ? k_ : 0.0);
  dV.noalias() = ends_.C().transpose() * (a * d);
}

void LinearSpring::hessian(const VectorView& q, MatrixOut H) const {
  // d2V/dq2 = k (1 - L0/l) C^T C + k L0 / l^3 (C^T d)(C^T d)^T.
  const Vector3 d = ends_.separation(q);
  const double l = d.norm();
  if (!(l > 0.0)) {
    H = (L0_ == 0.0 ? k_ : 0.0) * ends_.CtC();
    return;
  }
  const PointPair::LocalVector Ctd = ends_.transpose_times(d);
  H = k_ * (1.0 - L0_ / l) * ends_.CtC();
  H.noalias() += (k_ * L0_ / (l * l * l)) * Ctd * Ctd.transpose();
}

void LinearSpring::discrete_gradient(const VectorView& q1, const VectorView& q2,
                                     VectorOut dV) const {
  // dV = s C^T (d1 + d2), s = k/2 (1 - 2 L0 / (l1 + l2)).
  const Vector3 d1 = ends_.separation(q1), d2 = ends_.separation(q2);
  const double lsum = d1.norm() + d2.norm();
  const double s = lsum > 0.0 ? 0.5 * k_ * (1.0 - 2.0 * L0_ / lsum) : (L0_ == 0.0 ? 0.5 * k_ : 0.0);
  dV.noalias() = ends_.C().transpose() * (s * (d1 + d2));
}

void LinearSpring::discrete_gradient_derivative(const VectorView& q1, const VectorView& q2,
                                                MatrixOut H) const {
  // d/dq2 [s C^T (d1 + d2)] = s C^T C + C^T (d1 + d2) (ds/dq2)^T,
  // ds/dq2 = k L0 / (l1 + l2)^2 dl2/dq2,  dl2/dq2 = C^T d2 / l2.
  const Vector3 d1 = ends_.separation(q1), d2 = ends_.separation(q2);
  const double l2 = d2.norm();
  const double lsum = d1.norm() + l2;
  if (!(lsum > 0.0)) {
    H = (L0_ == 0.0 ? 0.5 * k_ : 0.0) * ends_.CtC();
    return;
  }
  const double s = 0.5 * k_ * (1.0 - 2.0 * L0_ / lsum);
  H = s * ends_.CtC();
  if (L0_ == 0.0 || !(l2 > 0.0)) return;
  const PointPair::LocalVector Ct_dsum = ends_.transpose_times(d1 + d2);
  const PointPair::LocalVector Ct_d2 = ends_.transpose_times(d2);
  H.noalias() += (k_ * L0_ / (lsum * lsum * l2)) * Ct_dsum * Ct_d2.transpose();
}

}  // namespace hamilton
