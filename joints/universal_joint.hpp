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
#include "frame_tree_joint.hpp"

namespace hamilton {

class UniversalJoint final : public FrameJoint, public FrameTreeJoint {
 public:
  UniversalJoint(std::string name, const Body* body_A, const FramePlacement& X_AF,
                 const Body* body_B, const FramePlacement& X_BM);

  std::string_view type() const override { return "universal"; }

  // The reduced step's piece (frame_tree_joint.hpp; docs/theory.md, reduced unknowns).
  int tree_coordinate_count() const override { return 2; }
  /// S = [x_F, y_M], U = 0: the cross row's rate is -(w_B - w_A) . (x_F x y_M).
  void relative_twist(const VectorView& q, MatrixOut S, MatrixOut U_w,
                      MatrixOut U_nu) const override;
  /// R_rel = exp(nu_x [x_F]x) exp(nu_y [y_M]x), ds = -s(q): R_FM -> Rx(nu_x) R_FM Ry(nu_y).
  void motion_start(const VectorView& q, MotionStart& start) const override;
  void relative_motion_from(const MotionStart& start, const Matrix3& dQ_A, const VectorView& nu,
                            Matrix3& dR_rel, Vector3& ds) const override;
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
