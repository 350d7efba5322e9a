#include "prismatic_joint.hpp"

#include "frame_yaml.hpp"

namespace hamilton {

PrismaticJoint::PrismaticJoint(std::string name, const Body* body_A, const FramePlacement& X_AF,
                               const Body* body_B, const FramePlacement& X_BM)
    : FrameJoint(std::move(name), "prismatic", body_A, X_AF, body_B, X_BM, true) {
  add_lock_rows();
  add_offset_row(0);
  add_offset_row(1);
}

void PrismaticJoint::joint_coordinates(const VectorView& q, const VectorView& v, VectorOut position,
                                       VectorOut rate) const {
  offset_along(state_A(q, v), state_B(q, v), 2, position[0], rate[0]);
}

}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(joint, prismatic) {
  using namespace hamilton;
  return frame_joint_type<PrismaticJoint>(
      "prismatic",
      "a slider along the frames' z axis, no rotation (5 rows); coordinate the displacement",
      {true, true, 1}, true, {"prismatic"});
}
