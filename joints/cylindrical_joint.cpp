#include "cylindrical_joint.hpp"

#include "frame_yaml.hpp"

namespace hamilton {

CylindricalJoint::CylindricalJoint(std::string name, const Body* body_A, const FramePlacement& X_AF,
                                   const Body* body_B, const FramePlacement& X_BM)
    : FrameJoint(std::move(name), "cylindrical", body_A, X_AF, body_B, X_BM, true),
      FrameTreeJoint(frame_A(), frame_B()) {
  add_axis_rows();
  add_offset_row(0);
  add_offset_row(1);
}

void CylindricalJoint::relative_twist(const VectorView& q, MatrixOut S, MatrixOut U_w,
                                      MatrixOut U_nu) const {
  S.col(0).setZero();
  S.col(1) = value_at(frame_A().axis(2), q);
  U_w = common_rotation_of(frame_separation(q));
  U_nu.col(0) = value_at(frame_A().axis(0), q).cross(value_at(frame_A().axis(1), q));
  U_nu.col(1).setZero();
}

// The start: z_F (0-2), s (3-5), z_F normalized (6-8), [z_F]x^2 normalized (9-17).
void CylindricalJoint::motion_start(const VectorView& q, MotionStart& start) const {
  slide_start(q, start);
  start.segment<3>(6) = start.segment<3>(0).normalized();
  const Matrix3 K = cross_matrix(start.segment<3>(6));
  Eigen::Map<Matrix3>(start.data() + 9) = K * K;
}

void CylindricalJoint::relative_motion_from(const MotionStart& start, const Matrix3& dQ_A,
                                            const VectorView& nu, Matrix3& dR_rel,
                                            Vector3& ds) const {
  dR_rel = rotation_increment_about(start.segment<3>(6),
                                    Eigen::Map<const Matrix3>(start.data() + 9), nu[1]);
  ds = slide_from(start, dQ_A, nu[0]);
}

std::string CylindricalJoint::joint_coordinate_name(int i) const {
  return i == 0 ? "displacement" : "angle";
}

void CylindricalJoint::joint_coordinates(const VectorView& q, const VectorView& v,
                                         VectorOut position, VectorOut rate) const {
  const FrameState A = state_A(q, v), B = state_B(q, v);
  offset_along(A, B, 2, position[0], rate[0]);
  angle_about_z(A, B, position[1], rate[1]);
}

}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(joint, cylindrical) {
  using namespace hamilton;
  return frame_joint_type<CylindricalJoint>(
      "cylindrical",
      "a slider that may turn about its z axis (4 rows); coordinates displacement and angle",
      {true, true, 2, false, true}, true);
}
