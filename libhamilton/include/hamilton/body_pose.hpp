#pragma once
// Where a body is: the world position of its frame's origin and the
// orientation of its axes, read from its coordinates through the body's own
// point and direction maps (so any Body type works). A body without extent
// (a particle) has a position only; its orientation is the identity.

#include <Eigen/Geometry>

#include "hamilton/body.hpp"
#include "hamilton/system.hpp"

namespace hamilton {

struct BodyPose {
  Vector3 position = Vector3::Zero();  ///< m, world: the body frame's origin
  Matrix3 R = Matrix3::Identity();     ///< columns: the body axes in world
  /// The unit quaternion of R, with w >= 0 (MuJoCo's sign convention).
  Eigen::Quaterniond quaternion() const;
};

/// The pose of `body` when the system's coordinates are q (all of them).
BodyPose body_pose(const Body& body, const Vector& q);

}  // namespace hamilton
