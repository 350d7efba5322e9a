#include "in_plane_revolute_joint.hpp"

#include "frame_yaml.hpp"

namespace hamilton {

InPlaneRevolute::InPlaneRevolute(std::string name, const Body* body_A, const FramePlacement& X_AF,
                                 const Body* body_B, const FramePlacement& X_BM)
    : HingeJoint(std::move(name), "in_plane_revolute", body_A, X_AF, body_B, X_BM, true),
      FrameTreeJoint(frame_A(), frame_B()) {
  add_offset_row(0);
  add_offset_row(1);
}

void InPlaneRevolute::relative_twist(const VectorView& q, MatrixOut S, MatrixOut U_w,
                                     MatrixOut U_nu) const {
  S.leftCols(3).setIdentity();
  S.col(3).setZero();
  U_w = common_rotation_of(frame_separation(q));
  U_nu.leftCols(3).setZero();
  U_nu.col(3) = value_at(frame_A().axis(0), q).cross(value_at(frame_A().axis(1), q));
}

// The start: z_F (0-2), s (3-5).
void InPlaneRevolute::motion_start(const VectorView& q, MotionStart& start) const {
  slide_start(q, start);
}

void InPlaneRevolute::relative_motion_from(const MotionStart& start, const Matrix3& dQ_A,
                                           const VectorView& nu, Matrix3& dR_rel,
                                           Vector3& ds) const {
  dR_rel = rotation_exp_increment(nu.head<3>());
  ds = slide_from(start, dQ_A, nu[3]);
}

}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(joint, in_plane_revolute) {
  using namespace hamilton;
  return frame_joint_type<InPlaneRevolute>("in_plane_revolute",
                                           "a hinge about z holding only the in-plane motion (2 "
                                           "rows), for planar loops; coordinate the angle",
                                           {true, true, 1, false, true}, true);
}
