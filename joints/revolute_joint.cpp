#include "revolute_joint.hpp"

namespace hamilton {

RevoluteJoint::RevoluteJoint(std::string name, const Body* body_A, const FramePlacement& X_AF,
                             const Body* body_B, const FramePlacement& X_BM)
    : HingeJoint(std::move(name), "revolute", body_A, X_AF, body_B, X_BM, true) {
  add_point_rows();
  add_axis_rows();
}

}  // namespace hamilton
