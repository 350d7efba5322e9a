#pragma once
// Prismatic (slider) joint along the frames' common z axis: 5 rows,
//   x_A . y_B = 0,  y_A . z_B = 0,  z_A . x_B = 0      (orientation locked, R_AB = I locally)
//   (p_B - p_A) . x_A = 0,  (p_B - p_A) . y_A = 0       (no slide across z_A)
// all bilinear. The frames must have the same orientation in the initial
// configuration. Joint coordinate "displacement" = (p_B - p_A) . z_A.

#include "frame_joint.hpp"
#include "frame_tree_joint.hpp"

namespace hamilton {

class PrismaticJoint final : public FrameJoint, public FrameTreeJoint {
 public:
  PrismaticJoint(std::string name, const Body* body_A, const FramePlacement& X_AF,
                 const Body* body_B, const FramePlacement& X_BM);

  std::string_view type() const override { return "prismatic"; }

  // The reduced step's piece (frame_tree_joint.hpp; docs/theory.md, reduced unknowns).
  int tree_coordinate_count() const override { return 1; }
  /// S = 0 (lock rows); the offset rows s . x_F, s . y_F (s = p_M - p_F) give
  /// dp_M - dp_F = -x* (x_F x s)^T w_A - y* (y_F x s)^T w_A + nu (x_F x y_F), x*, y* the
  /// dual basis of (x_F, y_F, z_F) at q (not orthonormal at a midpoint).
  void relative_twist(const VectorView& q, MatrixOut S, MatrixOut U_w,
                      MatrixOut U_nu) const override;
  /// dR_rel = 0, s_new = (s . z_F + nu) Q_A z_F.
  void motion_start(const VectorView& q, MotionStart& start) const override;
  void relative_motion_from(const MotionStart& start, const Matrix3& dQ_A, const VectorView& nu,
                            Matrix3& dR_rel, Vector3& ds) const override;
  int joint_coordinate_count() const override { return 1; }
  std::string joint_coordinate_name(int) const override { return "displacement"; }
  std::optional<JointCoordinateForm> coordinate_form(int) const override {
    return JointCoordinateForm{JointCoordinateKind::Displacement, 2};
  }
  void joint_coordinates(const VectorView& q, const VectorView& v, VectorOut position,
                         VectorOut rate) const override;
};

}  // namespace hamilton
