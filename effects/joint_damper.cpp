#include "joint_damper.hpp"

#include <cmath>

#include "hamilton/errors.hpp"

namespace hamilton {

namespace {

using Local = ScalarJointCoordinate::LocalVector;
using LocalMatrix = ScalarJointCoordinate::LocalMatrix;

}  // namespace

JointDamper::JointDamper(std::string name, const Constraint& joint, double damping, int coordinate)
    : Force(std::move(name), joint.bodies()),
      theta_(
          ScalarJointCoordinate::for_element("effect '" + this->name() + "'", joint, coordinate)),
      c_(damping) {
  if (!(std::isfinite(damping) && damping >= 0.0))
    throw ModelError("effect '" + this->name() + "': damping must be finite and >= 0");
}

void JointDamper::evaluate(const VectorView& q, const VectorView& v, double, VectorOut Q) const {
  theta_.gradient(q, Q);
  Q *= -c_ * Q.dot(v);
}

void JointDamper::jacobians(const VectorView& q, const VectorView& v, double, MatrixOut dQ_dq,
                            MatrixOut dQ_dv) const {
  // Q = -c (g . v) g:  dQ/dv = -c g g^T,  dQ/dq = -c [g (H v)^T + (g . v) H], H = d2theta/dq2.
  const Index n = theta_.local_size();
  Local g(n);
  theta_.gradient(q, g);
  LocalMatrix H = LocalMatrix::Zero(n, n);
  theta_.add_hessian(q, 1.0, H);
  const Local Hv = H * v;
  dQ_dv.noalias() = -c_ * g * g.transpose();
  dQ_dq.noalias() = -c_ * g * Hv.transpose();
  dQ_dq += (-c_ * g.dot(v)) * H;
}

}  // namespace hamilton
