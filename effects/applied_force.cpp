#include "applied_force.hpp"

#include "hamilton/body.hpp"
#include "hamilton/errors.hpp"

namespace hamilton {

AppliedForce::AppliedForce(std::string name, const Body& body, const Vector3& point_B,
                           TimeFunction3 force)
    : Force(std::move(name), {&body}), f_(std::move(force)) {
  if (body.coordinate_count() > 12)
    throw ModelError("effect '" + this->name() + "': body '" + body.name() +
                     "' has too many coordinates (at most 12)");
  B_ = body.point_map(point_B);
}

void AppliedForce::evaluate(const VectorView&, const VectorView&, double t, VectorOut Q) const {
  Q.noalias() = B_.transpose() * force(t);
}

void AppliedForce::jacobians(const VectorView&, const VectorView&, double, MatrixOut dQ_dq,
                             MatrixOut dQ_dv) const {
  dQ_dq.setZero();
  dQ_dv.setZero();
}

}  // namespace hamilton
