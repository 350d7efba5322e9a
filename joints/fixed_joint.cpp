#include "fixed_joint.hpp"

namespace hamilton {

FixedJoint::FixedJoint(std::string name, const Body* body_A, const FramePlacement& X_AF,
                       const Body* body_B, const FramePlacement& X_BM)
    : FrameJoint(std::move(name), "fixed", body_A, X_AF, body_B, X_BM, true) {
  add_point_rows();
  add_lock_rows();
}

}  // namespace hamilton
