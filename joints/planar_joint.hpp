#pragma once
// Planar joint: B's frame slides in A's x-y plane and turns about z_A.
// 3 rows, all bilinear:
//   z_A . x_B = 0,  z_A . y_B = 0      (normals parallel)
//   (p_B - p_A) . z_A = 0              (origin of B in A's plane)
// Joint coordinates "x" = (p_B - p_A) . x_A, "y" = (p_B - p_A) . y_A, and
// "angle" about z_A.

#include "frame_joint.hpp"

namespace hamilton {

class PlanarJoint final : public FrameJoint {
 public:
  PlanarJoint(std::string name, const Body* body_A, const FramePlacement& X_AF, const Body* body_B,
              const FramePlacement& X_BM);

  std::string_view type() const override { return "planar"; }
  int joint_coordinate_count() const override { return 3; }
  std::string joint_coordinate_name(int i) const override;
  std::optional<JointCoordinateForm> coordinate_form(int i) const override {
    if (i < 2) return JointCoordinateForm{JointCoordinateKind::Displacement, i};
    return JointCoordinateForm{JointCoordinateKind::Angle};
  }
  void joint_coordinates(const VectorView& q, const VectorView& v, VectorOut position,
                         VectorOut rate) const override;
};

}  // namespace hamilton
