#include "hamilton/body_pose.hpp"

namespace hamilton {

Eigen::Quaterniond BodyPose::quaternion() const {
  Eigen::Quaterniond quat(R);
  quat.normalize();  // the directors are orthonormal to round-off, not exactly
  if (quat.w() < 0.0) quat.coeffs() = -quat.coeffs();
  return quat;
}

BodyPose body_pose(const Body& body, const Vector& q) {
  const auto q_b = q.segment(body.offset(), body.coordinate_count());
  BodyPose p;
  p.position = body.point_map(Vector3::Zero()) * q_b;
  if (body.has_extent())
    for (int k = 0; k < 3; ++k) p.R.col(k) = body.direction_map(Vector3::Unit(k)) * q_b;
  return p;
}

}  // namespace hamilton
