#pragma once
// Prismatic (slider) joint along the frames' common z axis: 5 rows,
//   x_A . y_B = 0,  y_A . z_B = 0,  z_A . x_B = 0      (orientation locked, R_AB = I locally)
//   (p_B - p_A) . x_A = 0,  (p_B - p_A) . y_A = 0       (no slide across z_A)
// all bilinear. The frames must have the same orientation in the initial
// configuration. Joint coordinate "displacement" = (p_B - p_A) . z_A.

#include "frame_joint.hpp"

namespace hamilton {

class PrismaticJoint final : public FrameJoint {
 public:
  PrismaticJoint(std::string name, const Body* body_A, const FramePlacement& X_AF,
                 const Body* body_B, const FramePlacement& X_BM);

  std::string_view type() const override { return "prismatic"; }
  int joint_coordinate_count() const override { return 1; }
  std::string joint_coordinate_name(int) const override { return "displacement"; }
  std::optional<JointCoordinateForm> coordinate_form(int) const override {
    return JointCoordinateForm{JointCoordinateKind::Displacement, 2};
  }
  void joint_coordinates(const VectorView& q, const VectorView& v, VectorOut position,
                         VectorOut rate) const override;
};

}  // namespace hamilton
