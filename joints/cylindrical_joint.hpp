#pragma once
// Cylindrical joint: slide along and turn about the frames' common z axis.
// 4 rows, all bilinear:
//   z_A . x_B = 0,  z_A . y_B = 0                       (z_B parallel to z_A)
//   (p_B - p_A) . x_A = 0,  (p_B - p_A) . y_A = 0       (p_B on A's z axis)
// Joint coordinates "displacement" = (p_B - p_A) . z_A and "angle" about z_A.

#include "frame_joint.hpp"
#include "frame_tree_joint.hpp"

namespace hamilton {

class CylindricalJoint final : public FrameJoint, public FrameTreeJoint {
 public:
  CylindricalJoint(std::string name, const Body* body_A, const FramePlacement& X_AF,
                   const Body* body_B, const FramePlacement& X_BM);

  std::string_view type() const override { return "cylindrical"; }

  // The reduced step's piece (frame_tree_joint.hpp; docs/theory.md, reduced
  // unknowns); increments (displacement, angle) as the joint coordinates.
  int tree_coordinate_count() const override { return 2; }
  /// S = [0, z_F] (the axis rows, as the revolute's); U_w = -[s]x,
  /// U_nu = [x_F x y_F, 0] (the offset rows, as the prismatic's).
  void relative_twist(const VectorView& q, MatrixOut S, MatrixOut U_w,
                      MatrixOut U_nu) const override;
  /// R_rel = exp(nu_1 [z_F]x), s_new = (s . z_F + nu_0) Q_A z_F.
  void motion_start(const VectorView& q, MotionStart& start) const override;
  void relative_motion_from(const MotionStart& start, const Matrix3& dQ_A, const VectorView& nu,
                            Matrix3& dR_rel, Vector3& ds) const override;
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
