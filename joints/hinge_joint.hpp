#pragma once
// A frame joint whose one joint coordinate is the angle about z_A: "angle",
// atan2(x_B . y_A, x_B . x_A). The revolute joint and its in-plane variant
// differ only in their rows (revolute_joint.hpp, in_plane_revolute_joint.hpp).

#include "frame_joint.hpp"

namespace hamilton {

class HingeJoint : public FrameJoint {
 public:
  int joint_coordinate_count() const override { return 1; }
  std::string joint_coordinate_name(int) const override { return "angle"; }
  std::optional<JointCoordinateForm> coordinate_form(int) const override {
    return JointCoordinateForm{JointCoordinateKind::Angle};
  }
  void joint_coordinates(const VectorView& q, const VectorView& v, VectorOut position,
                         VectorOut rate) const override {
    angle_about_z(state_A(q, v), state_B(q, v), position[0], rate[0]);
  }

 protected:
  using FrameJoint::FrameJoint;
};

}  // namespace hamilton
