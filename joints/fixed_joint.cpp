#include "fixed_joint.hpp"

#include "frame_yaml.hpp"

namespace hamilton {

FixedJoint::FixedJoint(std::string name, const Body* body_A, const FramePlacement& X_AF,
                       const Body* body_B, const FramePlacement& X_BM)
    : FrameJoint(std::move(name), "fixed", body_A, X_AF, body_B, X_BM, true) {
  add_point_rows();
  add_lock_rows();
}

}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(joint, fixed) {
  using namespace hamilton;
  return frame_joint_type<FixedJoint>("fixed", "a weld: the frames coincide (6 rows)",
                                      {true, true, 0}, true, {"fixed"});
}
