#include "damper.hpp"

#include <cmath>

#include "hamilton/errors.hpp"

namespace hamilton {

LinearDamper::LinearDamper(std::string name, PointPair ends, double damping)
    : Force(std::move(name), ends.bodies()), ends_(std::move(ends)), c_(damping) {
  if (!(std::isfinite(damping) && damping >= 0.0))
    throw ModelError("effect '" + this->name() + "': damping must be >= 0 (N s/m)");
}

void LinearDamper::evaluate(const VectorView& q, const VectorView& v, double, VectorOut Q) const {
  const Vector3 d = ends_.separation(q);
  const double dd = d.squaredNorm();
  if (!(dd > 0.0)) {
    Q.setZero();
    return;
  }
  const Vector3 u = ends_.C() * v;
  Q.noalias() = ends_.C().transpose() * ((-c_ * d.dot(u) / dd) * d);
}

void LinearDamper::jacobians(const VectorView& q, const VectorView& v, double, MatrixOut dQ_dq,
                             MatrixOut dQ_dv) const {
  // Q = -c (a / e) C^T d with a = d . u, e = d . d:
  //   dQ/dv = -c/e (C^T d)(C^T d)^T,
  //   dQ/dq = -c/e [ (C^T d)(C^T (u - 2 a d / e))^T + a C^T C ].
  const Vector3 d = ends_.separation(q);
  const double e = d.squaredNorm();
  if (!(e > 0.0)) {
    dQ_dq.setZero();
    dQ_dv.setZero();
    return;
  }
  const Vector3 u = ends_.C() * v;
  const double a = d.dot(u);
  const PointPair::LocalVector Ctd = ends_.transpose_times(d);
  const PointPair::LocalVector Ctw = ends_.transpose_times(u - (2.0 * a / e) * d);
  dQ_dv.noalias() = (-c_ / e) * Ctd * Ctd.transpose();
  dQ_dq = (-c_ * a / e) * ends_.CtC();
  dQ_dq.noalias() += (-c_ / e) * Ctd * Ctw.transpose();
}

}  // namespace hamilton
