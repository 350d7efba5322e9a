#include "revolute_joint.hpp"

namespace hamilton {

RevoluteJoint::RevoluteJoint(std::string name, const Body* body_A, const FramePlacement& X_AF,
                             const Body* body_B, const FramePlacement& X_BM)
    : FrameJoint(std::move(name), "revolute", body_A, X_AF, body_B, X_BM, true) {
  add_point_rows();
  add_axis_rows();
}

void RevoluteJoint::joint_coordinates(const VectorView& q, const VectorView& v, VectorOut position,
                                      VectorOut rate) const {
  angle_about_z(state_A(q, v), state_B(q, v), position[0], rate[0]);
}

}  // namespace hamilton
