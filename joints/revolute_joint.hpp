#pragma once
// Revolute (hinge) joint about the frames' common z axis: 5 rows,
//   (p_B - p_A) . e_i = 0 (3, linear),  z_A . x_B = 0,  z_A . y_B = 0,
// the last two bilinear (they keep z_B parallel to z_A). Joint coordinate
// "angle": the rotation of B's frame about z_A, atan2(x_B . y_A, x_B . x_A).
//
// In a planar mechanism whose loop would be closed by a fifth spatial
// revolute, use InPlaneRevolute (in_plane_revolute_joint.hpp) for the
// closing joint: these 5 rows would be 3 dependent ones there.

#include "frame_tree_joint.hpp"
#include "hinge_joint.hpp"

namespace hamilton {

class RevoluteJoint final : public HingeJoint, public FrameTreeJoint {
 public:
  RevoluteJoint(std::string name, const Body* body_A, const FramePlacement& X_AF,
                const Body* body_B, const FramePlacement& X_BM);

  std::string_view type() const override { return "revolute"; }

  // The reduced step's piece (frame_tree_joint.hpp; docs/theory.md, reduced unknowns).
  int tree_coordinate_count() const override { return 1; }
  /// S = z_F(q), U = 0: the axis rows z_F . x_M, z_F . y_M leave w_B - w_A
  /// parallel to (z_F x x_M) x (z_F x y_M) = z_F (z_F . x_M x y_M) at any q.
  void relative_twist(const VectorView& q, MatrixOut S, MatrixOut U_w,
                      MatrixOut U_nu) const override;
  /// R_rel = exp(nu [z_F]x), ds = -s(q): p_M = p_F.
  void motion_start(const VectorView& q, MotionStart& start) const override;
  void relative_motion_from(const MotionStart& start, const Matrix3& dQ_A, const VectorView& nu,
                            Matrix3& dR_rel, Vector3& ds) const override;
};

}  // namespace hamilton
