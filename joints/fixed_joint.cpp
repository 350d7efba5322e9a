#include "fixed_joint.hpp"

#include "frame_yaml.hpp"
#include "hamilton/null_space.hpp"

namespace hamilton {

FixedJoint::FixedJoint(std::string name, const Body* body_A, const FramePlacement& X_AF,
                       const Body* body_B, const FramePlacement& X_BM)
    : FrameJoint(std::move(name), "fixed", body_A, X_AF, body_B, X_BM, true),
      FrameTreeJoint(frame_A(), frame_B()) {
  add_point_rows();
  add_lock_rows();
}

void FixedJoint::relative_twist(const VectorView&, MatrixOut, MatrixOut U_w, MatrixOut) const {
  U_w.topLeftCorner<3, 3>().setZero();  // (fixed size: no memset call)
}

// The start: -s.
void FixedJoint::motion_start(const VectorView& q, MotionStart& start) const {
  start.head<3>() = -separation_at(q);
}

void FixedJoint::relative_motion_from(const MotionStart& start, const Matrix3&, const VectorView&,
                                      Matrix3& dR_rel, Vector3& ds) const {
  dR_rel.setZero();
  ds = start.head<3>();
}

}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(joint, fixed) {
  using namespace hamilton;
  return frame_joint_type<FixedJoint>("fixed", "a weld: the frames coincide (6 rows)",
                                      {true, true, 0, false, true}, true, {"fixed"});
}
