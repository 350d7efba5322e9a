#pragma once
// Spherical (ball) joint: the frames' origins coincide, 3 linear rows
//   (p_B - p_A) . e_i = 0,  e_i the world axes.
// Works on particles too (a particle's frame is its position). Joint
// coordinates, when both frames have axes: the rotation vector of R_AB
// (B's frame in A's), expressed in A, "rx", "ry", "rz"; none otherwise.

#include "frame_joint.hpp"
#include "frame_tree_joint.hpp"

namespace hamilton {

class SphericalJoint final : public FrameJoint, public FrameTreeJoint {
 public:
  SphericalJoint(std::string name, const Body* body_A, const FramePlacement& X_AF,
                 const Body* body_B, const FramePlacement& X_BM);

  std::string_view type() const override { return "spherical"; }

  // The reduced step's piece (frame_tree_joint.hpp; docs/theory.md, reduced unknowns).
  int tree_coordinate_count() const override { return 3; }
  /// S = I, U = 0: only the point rows.
  void relative_twist(const VectorView& q, MatrixOut S, MatrixOut U_w,
                      MatrixOut U_nu) const override;
  /// R_rel = exp([nu]x), ds = -s(q): p_M = p_F.
  void motion_start(const VectorView& q, MotionStart& start) const override;
  void relative_motion_from(const MotionStart& start, const Matrix3& dQ_A, const VectorView& nu,
                            Matrix3& dR_rel, Vector3& ds) const override;
  int joint_coordinate_count() const override;
  std::string joint_coordinate_name(int i) const override;
  void joint_coordinates(const VectorView& q, const VectorView& v, VectorOut position,
                         VectorOut rate) const override;
};

}  // namespace hamilton
