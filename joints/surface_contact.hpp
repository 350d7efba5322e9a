#pragma once
// A body point, or a sphere on a body, against a surface fixed in the world
// (the bowl's paraboloid, the quadrics, the torus, the polynomial surfaces
// of surface.hpp): one unilateral row, the gap.
//
// A point (radius 0, frictionless): phi(q) = s F(x(q)) >= 0, x = B q, F the
// surface's function (zero on it, about the signed distance in m near it for
// every surface but the paraboloid, whose F = z - f(x, y) has |grad F| >= 1),
// s = +1 or -1 the side the point stays on. The row is point_on_surface's,
// signed, so it has the same discrete gradient: the midpoint Jacobian for a
// quadric (quadratic in q), the Gonzalez one in world space otherwise.
//
// A sphere of radius r (or a point with friction): the gap in m,
//
//   phi(q) = s d(c(q)) - r >= 0,
//
// d the signed distance from the centre c = B q to the surface, through its
// closest point found by Newton (offset_surface.hpp); its gradient is the
// unit normal at that point, its discrete gradient the Gonzalez one, so
// Gd (q2 - q1) = phi(q2) - phi(q1) still (docs/theory.md, unilateral
// constraints).
//
// With Coulomb's mu > 0 two rows more, a slip map as on the plane
// (plane_contact.hpp, Constraint::rolls()): with nu = s grad d(c) the normal
// towards the sphere and t_1, t_2 tangents at the contact point c - r nu,
//
//   W_k(q) = t_k(q)^T [B - r sum_j (nu(q) . d_j(q)) D_j],   D_j = direction_map(e_j),
//
// the velocity map of the body's material point at the contact; the slip
// over a step is s_k = W_k(qm) (q2 - q1), zero while rolling. The tangents
// follow the normal: t_1 is world x projected on the tangent plane (world z
// where the normal is within 18 degrees of x), t_2 = nu x t_1; the step's
// sticking and sliding laws do not depend on that choice.

#include <array>
#include <memory>

#include "hamilton/constraint.hpp"
#include "offset_surface.hpp"
#include "point_on_surface.hpp"

namespace hamilton {

class SurfaceContact final : public Constraint {
 public:
  /// point_B: the point, or the sphere's centre, in the body's frame (m);
  /// radius >= 0 (m); side +1: it stays where F >= 0, -1: where F <= 0;
  /// restitution in [0, 1]; friction (Coulomb's mu) >= 0.
  SurfaceContact(std::string name, const Body& body, const Vector3& point_B, double radius,
                 std::shared_ptr<const Surface> surface, double side, double restitution,
                 double friction = 0.0);

  std::string_view type() const override { return "surface_contact"; }
  int rows() const override { return friction_ > 0.0 ? 3 : 1; }
  std::string row_label(int r) const override;
  const Surface& surface() const { return *base_; }

  void evaluate(const VectorView& q, double t, VectorOut g) const override;
  void jacobian(const VectorView& q, double t, MatrixOut G) const override;
  void hessian_contract(const VectorView& q, double t, const VectorView& mu,
                        MatrixOut H) const override;
  bool is_quadratic() const override { return rows() == 1 && on_.is_quadratic(); }
  void discrete_gradient(const VectorView& q1, const VectorView& q2, double t,
                         MatrixOut Gd) const override;
  void discrete_gradient_derivative(const VectorView& q1, const VectorView& q2, double t,
                                    const VectorView& mu, MatrixOut H) const override;
  void acceleration_bias(const VectorView& q, const VectorView& v, double t,
                         VectorOut bias) const override;
  bool is_unilateral() const override { return true; }
  double restitution(int) const override { return restitution_; }
  double friction_coefficient() const override { return friction_; }
  bool rolls() const override { return friction_ > 0.0; }
  void rolling_slip(const VectorView& q1, const VectorView& q2, VectorOut s,
                    MatrixOut dS) const override;
  /// -lm_n (phi(q2) - phi(q1)) - lm_t . s: friction's work (the gap's term vanishes).
  double step_work(const VectorView& q1, const VectorView& q2, double t1, double h,
                   const VectorView& lm, VectorOut scratch) const override;
  WorkKind work_kind() const override {
    return friction_ > 0.0 ? WorkKind::Dissipation : WorkKind::None;
  }

 private:
  // Fixed storage (a body has at most 12 coordinates): no heap per call.
  using PointMap = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 12>;
  using RowPair = Eigen::Matrix<double, 2, Eigen::Dynamic, 0, 2, 12>;
  using Local = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 12, 1>;
  using Square = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 12, 12>;
  // The contact's frame at q: the normal nu towards the sphere, dnu/dc, the
  // tangents and their derivatives dt_k/dnu.
  struct Frame {
    Vector3 nu;
    Matrix3 dnu;
    std::array<Vector3, 2> t;
    std::array<Matrix3, 2> dt;
  };
  Frame frame(const VectorView& q) const;
  // W(q) (2 x k) and its derivatives: d(W u)/dq for a fixed u (2 x k), and
  // d(W^T mu_t)/dq for fixed tangential weights (k x k).
  void velocity_map(const VectorView& q, const Frame& f, RowPair& W) const;
  void slip_derivative(const VectorView& q, const Frame& f, const VectorView& u,
                       RowPair& out) const;
  void force_derivative(const VectorView& q, const Frame& f, double mu1, double mu2,
                        Square& out) const;

  std::shared_ptr<const Surface> base_;
  std::shared_ptr<const OffsetSurface> offset_;  // the sphere's, or the frictional point's
  PointOnSurface on_;          // the row F(x(q)) (or d - s r) and its derivatives, unsigned
  PointMap B_;                 // c = B q
  std::array<PointMap, 3> D_;  // d_j = D_j q (bodies with extent, r > 0)
  bool turns_ = false;         // D_ is set: the contact point moves over the body
  double radius_, side_, restitution_, friction_;
};

}  // namespace hamilton
