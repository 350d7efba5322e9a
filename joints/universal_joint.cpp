#include "universal_joint.hpp"

#include <cmath>

#include "frame_yaml.hpp"

namespace hamilton {

namespace {

// angle = atan2(s, c) with s = a . b, c = u . w, and its time derivative.
void dot_angle(const Vector3& a, const Vector3& a_dot, const Vector3& b, const Vector3& b_dot,
               const Vector3& u, const Vector3& u_dot, const Vector3& w, const Vector3& w_dot,
               double& angle, double& rate) {
  const double s = a.dot(b), c = u.dot(w);
  const double ds = a_dot.dot(b) + a.dot(b_dot), dc = u_dot.dot(w) + u.dot(w_dot);
  angle = std::atan2(s, c);
  rate = (c * ds - s * dc) / (c * c + s * s);
}

}  // namespace

UniversalJoint::UniversalJoint(std::string name, const Body* body_A, const FramePlacement& X_AF,
                               const Body* body_B, const FramePlacement& X_BM)
    : FrameJoint(std::move(name), "universal", body_A, X_AF, body_B, X_BM, true),
      FrameTreeJoint(frame_A(), frame_B()) {
  add_point_rows();
  add_row(frame_A().axis(0), frame_B().axis(1), 0.0, "cross, x_A . y_B");
}

void UniversalJoint::relative_twist(const VectorView& q, MatrixOut S, MatrixOut U_w,
                                    MatrixOut U_nu) const {
  S.col(0) = value_at(frame_A().axis(0), q);
  S.col(1) = value_at(frame_B().axis(1), q);
  U_w.setZero();
  U_nu.setZero();
}

// The start: x_F (0-2) and y_M (3-5) normalized, -s (6-8).
void UniversalJoint::motion_start(const VectorView& q, MotionStart& start) const {
  start.segment<3>(0) = value_at(frame_A().axis(0), q).normalized();
  start.segment<3>(3) = value_at(frame_B().axis(1), q).normalized();
  start.segment<3>(6) = -frame_separation(q);
}

void UniversalJoint::relative_motion_from(const MotionStart& start, const Matrix3&,
                                          const VectorView& nu, Matrix3& dR_rel,
                                          Vector3& ds) const {
  const Matrix3 dX = rotation_increment_about(start.segment<3>(0), nu[0]);
  const Matrix3 dY = rotation_increment_about(start.segment<3>(3), nu[1]);
  dR_rel = dX + dY + dX * dY;
  ds = start.segment<3>(6);
}

std::string UniversalJoint::joint_coordinate_name(int i) const {
  return i == 0 ? "angle_x" : "angle_y";
}

void UniversalJoint::joint_coordinates(const VectorView& q, const VectorView& v, VectorOut position,
                                       VectorOut rate) const {
  const FrameState A = state_A(q, v), B = state_B(q, v);
  // y_B in A's frame is (0, cos a, sin a); x_A in B's frame is (cos b, 0, sin b).
  dot_angle(A.e[2], A.e_dot[2], B.e[1], B.e_dot[1], A.e[1], A.e_dot[1], B.e[1], B.e_dot[1],
            position[0], rate[0]);
  dot_angle(A.e[0], A.e_dot[0], B.e[2], B.e_dot[2], A.e[0], A.e_dot[0], B.e[0], B.e_dot[0],
            position[1], rate[1]);
}

}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(joint, universal) {
  using namespace hamilton;
  return frame_joint_type<UniversalJoint>("universal",
                                          "a Cardan joint: origins coincide, two axes stay "
                                          "perpendicular (4 rows); coordinates two angles",
                                          {true, true, 2, false, true}, true);
}
