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
//
// A sphere (r > 0) on a rotating body rolls: its contact point is the
// material point p = xi - r R^T n, which moves over the body as it turns,
// so the no-slip condition is non-holonomic. Its tangential rows are then a
// slip map (Constraint::rolls()): the velocity map
//
//   W_k(q) = t_k^T [B(xi) - r sum_j (n . d_j(q)) D_j],   D_j = direction_map(e_j),
//
// the slip over a step s_k = W_k(qm) (q2 - q1) (qm the midpoint), and the
// force term W(qm)^T mu_t: the friction's work over the step is exactly
// -lambda_t . s, zero while rolling (docs/theory.md, rolling).

#include "hamilton/body.hpp"
#include "hamilton/constraint.hpp"

namespace hamilton {

class PlaneContact final : public Constraint {
 public:
  /// centre_B in the body's frame (m); plane_point, normal in world (normal
  /// need not be unit: it is normalized); radius >= 0 (m); restitution in
  /// [0, 1]; friction (Coulomb's mu) >= 0 (a sphere, radius > 0, on a
  /// rotating body rolls, see above).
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
    bias.setZero();  // unilateral rows: never asked (the bilateral index-1 system only)
  }
  bool rolls() const override { return !rolling_.empty(); }
  void rolling_slip(const VectorView& q1, const VectorView& q2, VectorOut s,
                    MatrixOut dS) const override;
  /// Rolling: the gap's term and the slip's, -lm_n (phi(q2) - phi(q1)) - lm_t . s.
  double step_work(const VectorView& q1, const VectorView& q2, double t1, double h,
                   const VectorView& lm, VectorOut scratch) const override;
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
  // Rolling: per body axis j, n^T D_j (n . d_j = n^T D_j q) and the rows
  // r t_k^T D_j; empty unless the sphere rolls.
  struct RollingTerm {
    Matrix n_D;  // 1 x k
    Matrix t_D;  // 2 x k, times r
  };
  std::vector<RollingTerm> rolling_;
  // Fixed storage for the slip's temporaries (a body has at most 12 coordinates).
  using Local = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 12, 1>;
  using RowPair = Eigen::Matrix<double, 2, Eigen::Dynamic, 0, 2, 12>;
  // W(q)'s tangential rows into W (2 x k).
  void velocity_map(const VectorView& q, MatrixOut W) const;
  double restitution_;
  double friction_;
};

}  // namespace hamilton
