#include "revolute_joint.hpp"

#include "frame_yaml.hpp"
#include "hamilton/null_space.hpp"

namespace hamilton {

RevoluteJoint::RevoluteJoint(std::string name, const Body* body_A, const FramePlacement& X_AF,
                             const Body* body_B, const FramePlacement& X_BM)
    : HingeJoint(std::move(name), "revolute", body_A, X_AF, body_B, X_BM, true),
      FrameTreeJoint(frame_A(), frame_B()) {
  add_point_rows();
  add_axis_rows();
}

void RevoluteJoint::relative_twist(const VectorView& q, MatrixOut S, MatrixOut U_w,
                                   MatrixOut U_nu) const {
  S.col(0) = value_at(frame_A().axis(2), q);
  // (fixed sizes: a run-time block's setZero() is a call of memset)
  U_w.topLeftCorner<3, 3>().setZero();
  U_nu.topLeftCorner<3, 1>().setZero();
}

// The start: z_F normalized (0-2), [z_F]x^2 (3-11), -s (12-14).
void RevoluteJoint::motion_start(const VectorView& q, MotionStart& start) const {
  const Vector3 z = value_at(frame_A().axis(2), q).normalized();
  start.segment<3>(0) = z;
  const Matrix3 K = cross_matrix(z);
  Eigen::Map<Matrix3>(start.data() + 3) = K * K;
  start.segment<3>(12) = -separation_at(q);
}

void RevoluteJoint::relative_motion_from(const MotionStart& start, const Matrix3&,
                                         const VectorView& nu, Matrix3& dR_rel, Vector3& ds) const {
  dR_rel = rotation_increment_about(start.segment<3>(0),
                                    Eigen::Map<const Matrix3>(start.data() + 3), nu[0]);
  ds = start.segment<3>(12);
}

}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(joint, revolute) {
  using namespace hamilton;
  return frame_joint_type<RevoluteJoint>(
      "revolute", "a hinge about the frames' common z axis (5 rows); coordinate the angle",
      {true, true, 1, false, true}, true, {"revolute", "continuous"});
}
