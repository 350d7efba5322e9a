#pragma once
// Fixed (weld) joint: the frames coincide. 6 rows,
//   (p_B - p_A) . e_i = 0 (3, linear),
//   x_A . y_B = 0,  y_A . z_B = 0,  z_A . x_B = 0  (3, bilinear: R_AB = I locally).
// The frames must have the same orientation in the initial configuration.
// No joint coordinates.

#include "frame_joint.hpp"
#include "frame_tree_joint.hpp"

namespace hamilton {

class FixedJoint final : public FrameJoint, public FrameTreeJoint {
 public:
  FixedJoint(std::string name, const Body* body_A, const FramePlacement& X_AF, const Body* body_B,
             const FramePlacement& X_BM);

  std::string_view type() const override { return "fixed"; }

  // The reduced step's piece (frame_tree_joint.hpp; docs/theory.md, reduced unknowns).
  int tree_coordinate_count() const override { return 0; }
  /// S, U empty: the lock rows leave no relative rotation, the point rows no slide.
  void relative_twist(const VectorView& q, MatrixOut S, MatrixOut U_w,
                      MatrixOut U_nu) const override;
  /// dR_rel = 0, ds = -s(q): p_M = p_F.
  void motion_start(const VectorView& q, MotionStart& start) const override;
  void relative_motion_from(const MotionStart& start, const Matrix3& dQ_A, const VectorView& nu,
                            Matrix3& dR_rel, Vector3& ds) const override;
  int joint_coordinate_count() const override { return 0; }
  std::string joint_coordinate_name(int) const override { return {}; }
  void joint_coordinates(const VectorView&, const VectorView&, VectorOut,
                         VectorOut) const override {}
};

}  // namespace hamilton
