#include "viscous_drag.hpp"

#include <cmath>

#include "hamilton/body.hpp"
#include "hamilton/errors.hpp"

namespace hamilton {

ViscousDrag::ViscousDrag(std::string name, const Body& body, const Vector3& point_B,
                         double coefficient)
    : Force(std::move(name), {&body}), c_(coefficient) {
  if (!(std::isfinite(coefficient) && coefficient >= 0.0))
    throw ModelError("effect '" + this->name() + "': drag coefficient must be >= 0 (N s/m)");
  const Matrix B = body.point_map(point_B);
  BtB_ = B.transpose() * B;
}

void ViscousDrag::evaluate(const VectorView&, const VectorView& v, double, VectorOut Q) const {
  Q.noalias() = -c_ * (BtB_ * v);
}

void ViscousDrag::jacobians(const VectorView&, const VectorView&, double, MatrixOut dQ_dq,
                            MatrixOut dQ_dv) const {
  dQ_dq.setZero();
  dQ_dv = -c_ * BtB_;
}

}  // namespace hamilton
