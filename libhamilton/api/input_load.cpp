#include "hamilton/input_load.hpp"

#include <Eigen/Geometry>

#include "hamilton/errors.hpp"

namespace hamilton {

namespace {

Matrix3 cross_matrix(const Vector3& a) {
  Matrix3 m;
  m << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return m;
}

}  // namespace

InputLoad::InputLoad(std::string name, const Body& body, const Vector3& point_B)
    : Force(std::move(name), {&body}), has_extent_(body.has_extent()) {
  if (body.coordinate_count() > 12)
    throw ModelError("input load '" + this->name() + "': body '" + body.name() + "' has " +
                     std::to_string(body.coordinate_count()) + " coordinates; at most 12");
  if (!point_B.allFinite())
    throw ModelError("input load '" + this->name() + "': the point must be finite");
  B_ = body.point_map(point_B);
  const Vector3 c = body.centre_of_mass();
  for (int k = 0; k < 3; ++k)
    D_[static_cast<std::size_t>(k)] =
        has_extent_ ? PointMap(body.point_map(c + Vector3::Unit(k)) - body.point_map(c))
                    : PointMap(PointMap::Zero(3, body.coordinate_count()));
}

void InputLoad::set(const Vector3& force, const Vector3& torque) {
  if (!force.allFinite() || !torque.allFinite())
    throw ModelError("input load '" + name() + "': force and torque must be finite");
  if (!has_extent_ && !torque.isZero(0.0))
    throw ModelError("input load '" + name() + "': body '" + bodies().front()->name() +
                     "' has no orientation (a particle); it cannot take a torque");
  force_ = force;
  torque_ = torque;
}

void InputLoad::evaluate(const VectorView& q, const VectorView&, double, VectorOut Q) const {
  Q.noalias() = B_.transpose() * force_;
  if (!has_extent_) return;
  for (const auto& D : D_) {
    const Vector3 d = D * q;
    Q.noalias() += 0.5 * (D.transpose() * torque_.cross(d));
  }
}

void InputLoad::jacobians(const VectorView&, const VectorView&, double, MatrixOut dQ_dq,
                          MatrixOut dQ_dv) const {
  dQ_dq.setZero();
  dQ_dv.setZero();
  if (!has_extent_) return;
  const Matrix3 T = cross_matrix(torque_);
  for (const auto& D : D_) dQ_dq.noalias() += 0.5 * (D.transpose() * T * D);
}

}  // namespace hamilton
