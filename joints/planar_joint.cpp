#include "planar_joint.hpp"

#include "frame_yaml.hpp"

namespace hamilton {

PlanarJoint::PlanarJoint(std::string name, const Body* body_A, const FramePlacement& X_AF,
                         const Body* body_B, const FramePlacement& X_BM)
    : FrameJoint(std::move(name), "planar", body_A, X_AF, body_B, X_BM, true),
      FrameTreeJoint(frame_A(), frame_B()) {
  add_axis_rows();
  add_offset_row(2);
}

void PlanarJoint::relative_twist(const VectorView& q, MatrixOut S, MatrixOut U_w,
                                 MatrixOut U_nu) const {
  const Vector3 x = value_at(frame_A().axis(0), q), y = value_at(frame_A().axis(1), q),
                z = value_at(frame_A().axis(2), q);
  S.leftCols(2).setZero();
  S.col(2) = z;
  // d/dt (s . z_F) = (dp_M - dp_F) . z_F + w_A . (z_F x s): zero for -[s]x w_A
  // and for any slide normal to z_F.
  U_w = common_rotation_of(frame_separation(q));
  U_nu.col(0) = y.cross(z);
  U_nu.col(1) = z.cross(x);
  U_nu.col(2).setZero();
}

// The start: x_F, y_F (0-5), z_F normalized (6-8), (s . z_F) z_F (9-11), s's
// in-plane part (12-14).
void PlanarJoint::motion_start(const VectorView& q, MotionStart& start) const {
  const Vector3 z = value_at(frame_A().axis(2), q);
  const Vector3 s = frame_separation(q);
  start.segment<3>(0) = value_at(frame_A().axis(0), q);
  start.segment<3>(3) = value_at(frame_A().axis(1), q);
  start.segment<3>(6) = z.normalized();
  start.segment<3>(9) = s.dot(z) * z;
  start.segment<3>(12) = s - start.segment<3>(9);
}

void PlanarJoint::relative_motion_from(const MotionStart& start, const Matrix3& dQ_A,
                                       const VectorView& nu, Matrix3& dR_rel, Vector3& ds) const {
  dR_rel = rotation_increment_about(start.segment<3>(6), nu[2]);
  // In increments: the in-plane part of s (the row's round-off taken out), moved and turned.
  const Vector3 slide = nu[0] * start.segment<3>(0) + nu[1] * start.segment<3>(3);
  ds = (slide - start.segment<3>(9)) + dQ_A * (start.segment<3>(12) + slide);
}

std::string PlanarJoint::joint_coordinate_name(int i) const {
  static const char* names[] = {"x", "y", "angle"};
  return names[i];
}

void PlanarJoint::joint_coordinates(const VectorView& q, const VectorView& v, VectorOut position,
                                    VectorOut rate) const {
  const FrameState A = state_A(q, v), B = state_B(q, v);
  offset_along(A, B, 0, position[0], rate[0]);
  offset_along(A, B, 1, position[1], rate[1]);
  angle_about_z(A, B, position[2], rate[2]);
}

}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(joint, planar) {
  using namespace hamilton;
  return frame_joint_type<PlanarJoint>(
      "planar", "M moves in the xy plane of F and turns about z (3 rows); coordinates x, y, angle",
      {true, true, 3, false, true}, true, {"planar"});
}
