#pragma once
// Cylindrical joint: slide along and turn about the frames' common z axis.
// 4 rows, all bilinear:
//   z_A . x_B = 0,  z_A . y_B = 0                       (z_B parallel to z_A)
//   (p_B - p_A) . x_A = 0,  (p_B - p_A) . y_A = 0       (p_B on A's z axis)
// Joint coordinates "displacement" = (p_B - p_A) . z_A and "angle" about z_A.

#include "frame_joint.hpp"

namespace hamilton {

class CylindricalJoint final : public FrameJoint {
 public:
  CylindricalJoint(std::string name, const Body* body_A, const FramePlacement& X_AF,
                   const Body* body_B, const FramePlacement& X_BM);

  std::string_view type() const override { return "cylindrical"; }
  int joint_coordinate_count() const override { return 2; }
  std::string joint_coordinate_name(int i) const override;
  std::optional<JointCoordinateForm> coordinate_form(int i) const override {
    if (i == 0) return JointCoordinateForm{JointCoordinateKind::Displacement, 2};
    return JointCoordinateForm{JointCoordinateKind::Angle};
  }
  void joint_coordinates(const VectorView& q, const VectorView& v, VectorOut position,
                         VectorOut rate) const override;
};

}  // namespace hamilton
