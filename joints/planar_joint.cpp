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

void PlanarJoint::relative_motion(const VectorView& q, const Matrix3& dQ_A, const VectorView& nu,
                                  Matrix3& dR_rel, Vector3& ds) const {
  const Vector3 x = value_at(frame_A().axis(0), q), y = value_at(frame_A().axis(1), q),
                z = value_at(frame_A().axis(2), q);
  const Vector3 s = frame_separation(q);
  dR_rel = rotation_increment_about(z.normalized(), nu[2]);
  // In increments: the in-plane part of s (the row's round-off taken out), moved and turned.
  const Vector3 slide = nu[0] * x + nu[1] * y;
  const Vector3 in_plane = s - s.dot(z) * z;
  ds = (slide - s.dot(z) * z) + dQ_A * (in_plane + slide);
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
