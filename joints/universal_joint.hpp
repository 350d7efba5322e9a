#pragma once
// Universal (Hooke) joint: rotation about x_A (fixed in A) and about y_B
// (fixed in B), which stay perpendicular. 4 rows:
//   (p_B - p_A) . e_i = 0 (3, linear),   x_A . y_B = 0.
// Why x_A and y_B: with the frames coincident at zero angles the cross
// (x_A, y_B) is an orthogonal pair, and B = A Rx(a) Ry(b) keeps it so, which
// is exactly the Hooke joint's two-axis rotation. Joint coordinates
// "angle_x" = a = atan2(z_A . y_B, y_A . y_B) and
// "angle_y" = b = atan2(x_A . z_B, x_A . x_B).

#include "frame_joint.hpp"

namespace hamilton {

class UniversalJoint final : public FrameJoint {
 public:
  UniversalJoint(std::string name, const Body* body_A, const FramePlacement& X_AF,
                 const Body* body_B, const FramePlacement& X_BM);

  std::string_view type() const override { return "universal"; }
  int joint_coordinate_count() const override { return 2; }
  std::string joint_coordinate_name(int i) const override;
  // angle_x = atan2(y_B . z_A, y_B . y_A), angle_y = atan2(z_B . x_A, x_B . x_A).
  std::optional<JointCoordinateForm> coordinate_form(int i) const override {
    if (i == 0) return JointCoordinateForm{JointCoordinateKind::Angle, 2, 1, 1, 2, 1};
    return JointCoordinateForm{JointCoordinateKind::Angle, 2, 0, 0, 0, 2};
  }
  void joint_coordinates(const VectorView& q, const VectorView& v, VectorOut position,
                         VectorOut rate) const override;
};

}  // namespace hamilton
