#pragma once
// A revolute joint restricted to its in-plane rows, for the joint that
// closes a loop of a planar mechanism: 2 rows,
//   (p_B - p_A) . x_A = 0,   (p_B - p_A) . y_A = 0,
// with z_A the hinge axis (normal to the plane of motion).
//
// When to use it: in a planar loop (a four-bar, a slider-crank) whose other
// joints already keep every body in its plane with its axis along the
// normal, a spatial revolute closing the loop adds 3 rows that follow from
// the others (the out-of-plane position row and both axis rows): a planar
// four-bar of 4 spatial revolutes has rank 35 of 38 rows (docs/theory.md, closed loops), and
// its Newton matrix is singular. This joint keeps only the 2 independent
// rows, so the rows stay independent in any world frame. It does NOT hold
// the bodies in the plane by itself: used alone between two free bodies it
// would let them separate along z_A and tilt. Joint coordinate "angle" as
// for RevoluteJoint.

#include "frame_tree_joint.hpp"
#include "hinge_joint.hpp"

namespace hamilton {

class InPlaneRevolute final : public HingeJoint, public FrameTreeJoint {
 public:
  InPlaneRevolute(std::string name, const Body* body_A, const FramePlacement& X_AF,
                  const Body* body_B, const FramePlacement& X_BM);

  std::string_view type() const override { return "in_plane_revolute"; }

  // The reduced step's piece (frame_tree_joint.hpp; docs/theory.md, reduced
  // unknowns), for the rare tree where it is an edge (it usually closes a
  // loop, as a cut joint): increments (a relative rotation vector, the slide
  // along z_F), as a spherical joint on a prismatic's axis.
  int tree_coordinate_count() const override { return 4; }
  /// S = [I, 0]; U_w = -[s]x, U_nu = [0, x_F x y_F].
  void relative_twist(const VectorView& q, MatrixOut S, MatrixOut U_w,
                      MatrixOut U_nu) const override;
  /// R_rel = exp([nu_0..2]x), s_new = (s . z_F + nu_3) Q_A z_F.
  void motion_start(const VectorView& q, MotionStart& start) const override;
  void relative_motion_from(const MotionStart& start, const Matrix3& dQ_A, const VectorView& nu,
                            Matrix3& dR_rel, Vector3& ds) const override;
};

}  // namespace hamilton
