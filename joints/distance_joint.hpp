#pragma once
// Distance joint (massless rod): one quadratic row
//   |x_B - x_A|^2 - L^2 = 0
// between a point of A and a point of B (either may be the world; particles
// allowed). Written on the squared distance so that the midpoint gradient
// is exact; L must be positive (at L = 0 the row's gradient vanishes on the
// constraint: use a spherical joint). No joint coordinates.

#include "frame_joint.hpp"

namespace hamilton {

class DistanceJoint final : public FrameJoint {
 public:
  /// point_A, point_B in their bodies' frames (world coordinates for the
  /// world); length L in m.
  DistanceJoint(std::string name, const Body* body_A, const Vector3& point_A, const Body* body_B,
                const Vector3& point_B, double length);

  std::string_view type() const override { return "distance"; }
  double length() const { return length_; }
  int joint_coordinate_count() const override { return 0; }
  std::string joint_coordinate_name(int) const override { return {}; }
  void joint_coordinates(const VectorView&, const VectorView&, VectorOut,
                         VectorOut) const override {}

 private:
  double length_;
};

}  // namespace hamilton
