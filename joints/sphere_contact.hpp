#pragma once
// Two spheres that cannot pass into each other: a sphere of radius r_A on
// body A and one of radius r_B on body B (either side may be the world;
// particles allowed), one unilateral row on the squared distance of the
// centres,
//
//   phi(q) = |x_B - x_A|^2 - (r_A + r_B)^2 >= 0,
//
// quadratic in q (the centres are linear in q), so the midpoint gradient is
// an exact discrete gradient: Gd (q2 - q1) = phi(q2) - phi(q1) (docs/theory.md,
// unilateral constraints). Near contact phi ~ 2 (r_A + r_B) (|x_B - x_A| -
// r_A - r_B), so gap_scale = 1 / (2 (r_A + r_B)) turns it into metres.
// Frictionless: the contact force is along the line of centres.

#include "frame_joint.hpp"

namespace hamilton {

class SphereContact final : public FrameJoint {
 public:
  /// centre_A, centre_B in their bodies' frames (world coordinates for the
  /// world), radii >= 0 with r_A + r_B > 0 (m), restitution in [0, 1].
  SphereContact(std::string name, const Body* body_A, const Vector3& centre_A, double radius_A,
                const Body* body_B, const Vector3& centre_B, double radius_B, double restitution);

  std::string_view type() const override { return "sphere_contact"; }
  bool is_unilateral() const override { return true; }
  double restitution(int) const override { return restitution_; }
  double gap_scale(int) const override { return 0.5 / reach_; }
  /// r_A + r_B (m): the centres' distance at contact.
  double reach() const { return reach_; }
  int joint_coordinate_count() const override { return 0; }
  std::string joint_coordinate_name(int) const override { return {}; }
  void joint_coordinates(const VectorView&, const VectorView&, VectorOut,
                         VectorOut) const override {}

 private:
  double reach_, restitution_;
};

}  // namespace hamilton
