#pragma once
// Revolute (hinge) joint about the frames' common z axis: 5 rows,
//   (p_B - p_A) . e_i = 0 (3, linear),  z_A . x_B = 0,  z_A . y_B = 0,
// the last two bilinear (they keep z_B parallel to z_A). Joint coordinate
// "angle": the rotation of B's frame about z_A, atan2(x_B . y_A, x_B . x_A).
//
// In a planar mechanism whose loop would be closed by a fifth spatial
// revolute, use InPlaneRevolute (in_plane_revolute_joint.hpp) for the
// closing joint: these 5 rows would be 3 dependent ones there.

#include "hinge_joint.hpp"

namespace hamilton {

class RevoluteJoint final : public HingeJoint {
 public:
  RevoluteJoint(std::string name, const Body* body_A, const FramePlacement& X_AF,
                const Body* body_B, const FramePlacement& X_BM);

  std::string_view type() const override { return "revolute"; }
};

}  // namespace hamilton
