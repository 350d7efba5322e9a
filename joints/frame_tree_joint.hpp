#pragma once
// The tree-joint piece (hamilton/null_space.hpp) common to frame joints: the
// bodies on either side and the frames' origins. Each joint type adds its own
// null-space block and relative motion (docs/theory.md, reduced unknowns).

#include "frame.hpp"
#include "hamilton/null_space.hpp"

namespace hamilton {

class FrameTreeJoint : public TreeJoint {
 public:
  const Body* side_body(int side) const override { return side == 0 ? F_.body() : M_.body(); }
  void frame_origins(const VectorView& q, Vector3& p_F, Vector3& p_M) const override {
    p_F = F_.origin().value(q);
    p_M = M_.origin().value(q);
  }

 protected:
  /// F and M: the joint's frames (members of the joint, which outlive this).
  FrameTreeJoint(const Frame& F, const Frame& M) : F_(F), M_(M) {}
  const Frame& F_;
  const Frame& M_;
};

}  // namespace hamilton
