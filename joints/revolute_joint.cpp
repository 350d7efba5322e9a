#include "revolute_joint.hpp"

#include "frame_yaml.hpp"

namespace hamilton {

RevoluteJoint::RevoluteJoint(std::string name, const Body* body_A, const FramePlacement& X_AF,
                             const Body* body_B, const FramePlacement& X_BM)
    : HingeJoint(std::move(name), "revolute", body_A, X_AF, body_B, X_BM, true) {
  add_point_rows();
  add_axis_rows();
}

}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(joint, revolute) {
  using namespace hamilton;
  return frame_joint_type<RevoluteJoint>(
      "revolute", "a hinge about the frames' common z axis (5 rows); coordinate the angle",
      {true, true, 1}, true, {"revolute", "continuous"});
}
