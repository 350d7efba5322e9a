#pragma once
// A sphere (or point) on a body against a plane fixed in the world: one
// unilateral row, the gap
//
//   phi(q) = n . (x(q) - p0) - r >= 0,
//
// x the sphere's centre on the body (x = B(xi) q, linear in q), p0 a point
// of the plane, n its unit normal towards the side the sphere stays on, r
// the radius (0: a point). Linear in q, so G is constant and the midpoint
// gradient is exact (docs/theory.md, unilateral constraints). Frictionless
// by default (the contact force along n); with Coulomb's mu > 0 two rows
// more, the point's coordinates t_k . x(q) along two unit tangents t_1, t_2
// of the plane (hamilton/coulomb_friction.hpp: held while sticking, the
// slip's measure while sliding), linear too.

#include "hamilton/body.hpp"
#include "hamilton/constraint.hpp"

namespace hamilton {

class PlaneContact final : public Constraint {
 public:
  /// centre_B in the body's frame (m); plane_point, normal in world (normal
  /// need not be unit: it is normalized); radius >= 0 (m); restitution in
  /// [0, 1]; friction (Coulomb's mu) >= 0, only at a point (radius 0) of a
  /// rotating body: a sphere's rolling contact point is not modelled.
  PlaneContact(std::string name, const Body& body, const Vector3& centre_B, double radius,
               const Vector3& plane_point, const Vector3& normal, double restitution,
               double friction = 0.0);

  std::string_view type() const override { return "plane_contact"; }
  int rows() const override { return friction_ > 0.0 ? 3 : 1; }
  std::string row_label(int r) const override;
  void evaluate(const VectorView& q, double t, VectorOut g) const override;
  void jacobian(const VectorView& q, double t, MatrixOut G) const override;
  void hessian_contract(const VectorView& q, double t, const VectorView& mu,
                        MatrixOut H) const override;
  bool is_quadratic() const override { return true; }
  bool has_constant_hessian() const override { return true; }
  void acceleration_bias(const VectorView&, const VectorView&, double,
                         VectorOut bias) const override {
    bias.setZero();  // every row linear in q
  }
  bool is_unilateral() const override { return true; }
  double restitution(int) const override { return restitution_; }
  double friction_coefficient() const override { return friction_; }
  /// With friction its tangential rows take energy (the default step_work,
  /// -lm . (g(q2) - g(q1)), is friction's work: the gap's term vanishes).
  WorkKind work_kind() const override {
    return friction_ > 0.0 ? WorkKind::Dissipation : WorkKind::None;
  }

 private:
  Matrix gradient_;  // rows n^T B, t_1^T B, t_2^T B: constant
  double offset_;    // -(n . p0) - r
  double restitution_;
  double friction_;
};

}  // namespace hamilton
