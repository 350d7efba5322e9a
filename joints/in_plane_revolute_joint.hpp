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

#include "hinge_joint.hpp"

namespace hamilton {

class InPlaneRevolute final : public HingeJoint {
 public:
  InPlaneRevolute(std::string name, const Body* body_A, const FramePlacement& X_AF,
                  const Body* body_B, const FramePlacement& X_BM);

  std::string_view type() const override { return "in_plane_revolute"; }
};

}  // namespace hamilton
