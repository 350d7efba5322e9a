#include "prismatic_joint.hpp"

#include <Eigen/Geometry>

#include "frame_yaml.hpp"
#include "hamilton/null_space.hpp"

namespace hamilton {

PrismaticJoint::PrismaticJoint(std::string name, const Body* body_A, const FramePlacement& X_AF,
                               const Body* body_B, const FramePlacement& X_BM)
    : FrameJoint(std::move(name), "prismatic", body_A, X_AF, body_B, X_BM, true),
      FrameTreeJoint(frame_A(), frame_B()) {
  add_lock_rows();
  add_offset_row(0);
  add_offset_row(1);
}

void PrismaticJoint::joint_coordinates(const VectorView& q, const VectorView& v, VectorOut position,
                                       VectorOut rate) const {
  offset_along(state_A(q, v), state_B(q, v), 2, position[0], rate[0]);
}

void PrismaticJoint::relative_twist(const VectorView& q, MatrixOut S, MatrixOut U_w,
                                    MatrixOut U_nu) const {
  const Vector3 x = value_at(frame_A().axis(0), q), y = value_at(frame_A().axis(1), q),
                z = value_at(frame_A().axis(2), q);
  const Vector3 s = separation_at(q);
  const double det = x.dot(y.cross(z));
  const Vector3 x_dual = y.cross(z) / det, y_dual = z.cross(x) / det;
  S.topLeftCorner<3, 1>().setZero();  // (fixed size: no memset call)
  // d/dt (s . x_F) = (dp_M - dp_F) . x_F + w_A . (x_F x s) = 0, and the same for y_F.
  U_w = -x_dual * x.cross(s).transpose() - y_dual * y.cross(s).transpose();
  U_nu.col(0) = x.cross(y);
}

// The start: z_F (0-2), s (3-5).
void PrismaticJoint::motion_start(const VectorView& q, MotionStart& start) const {
  slide_start(q, start);
}

void PrismaticJoint::relative_motion_from(const MotionStart& start, const Matrix3& dQ_A,
                                          const VectorView& nu, Matrix3& dR_rel,
                                          Vector3& ds) const {
  dR_rel.setZero();
  ds = slide_from(start, dQ_A, nu[0]);
}

}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(joint, prismatic) {
  using namespace hamilton;
  return frame_joint_type<PrismaticJoint>(
      "prismatic",
      "a slider along the frames' z axis, no rotation (5 rows); coordinate the displacement",
      {true, true, 1, false, true}, true, {"prismatic"});
}
