#pragma once
// Planar joint: B's frame slides in A's x-y plane and turns about z_A.
// 3 rows, all bilinear:
//   z_A . x_B = 0,  z_A . y_B = 0      (normals parallel)
//   (p_B - p_A) . z_A = 0              (origin of B in A's plane)
// Joint coordinates "x" = (p_B - p_A) . x_A, "y" = (p_B - p_A) . y_A, and
// "angle" about z_A.

#include "frame_joint.hpp"
#include "frame_tree_joint.hpp"

namespace hamilton {

class PlanarJoint final : public FrameJoint, public FrameTreeJoint {
 public:
  PlanarJoint(std::string name, const Body* body_A, const FramePlacement& X_AF, const Body* body_B,
              const FramePlacement& X_BM);

  std::string_view type() const override { return "planar"; }

  // The reduced step's piece (frame_tree_joint.hpp; docs/theory.md, reduced
  // unknowns); increments (x, y, angle) as the joint coordinates.
  int tree_coordinate_count() const override { return 3; }
  /// S = [0, 0, z_F]; U_w = -[s]x, U_nu = [y_F x z_F, z_F x x_F, 0] (normal
  /// to z_F at any q, x_F and y_F where the frame is orthonormal).
  void relative_twist(const VectorView& q, MatrixOut S, MatrixOut U_w,
                      MatrixOut U_nu) const override;
  /// R_rel = exp(nu_2 [z_F]x), s_new = Q_A (s - (s . z_F) z_F + nu_0 x_F + nu_1 y_F).
  void motion_start(const VectorView& q, MotionStart& start) const override;
  void relative_motion_from(const MotionStart& start, const Matrix3& dQ_A, const VectorView& nu,
                            Matrix3& dR_rel, Vector3& ds) const override;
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
