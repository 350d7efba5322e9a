#pragma once
// A body point against a surface fixed in the world (the bowl's paraboloid,
// the quadrics, the torus, the polynomial surfaces of surface.hpp): one
// unilateral row, the gap
//
//   phi(q) = s F(x(q)) >= 0,    x = B q,
//
// F the surface's function (zero on it, about the signed distance in m near
// it for every surface but the paraboloid, whose F = z - f(x, y) has
// |grad F| >= 1), s = +1 or -1 the side the point stays on. The row is
// point_on_surface's, signed, so it has the same discrete gradient: the
// midpoint Jacobian for a quadric (quadratic in q), the Gonzalez one in
// world space otherwise, Gd (q2 - q1) = phi(q2) - phi(q1) either way
// (docs/theory.md, unilateral constraints). Frictionless: the force is along
// grad F.

#include <memory>

#include "hamilton/constraint.hpp"
#include "point_on_surface.hpp"

namespace hamilton {

class SurfaceContact final : public Constraint {
 public:
  /// point_B in the body's frame (m); side +1: the point stays where F >= 0,
  /// -1: where F <= 0; restitution in [0, 1].
  SurfaceContact(std::string name, const Body& body, const Vector3& point_B,
                 std::shared_ptr<const Surface> surface, double side, double restitution);

  std::string_view type() const override { return "surface_contact"; }
  int rows() const override { return 1; }
  std::string row_label(int) const override;
  const Surface& surface() const { return on_.surface(); }

  void evaluate(const VectorView& q, double t, VectorOut g) const override;
  void jacobian(const VectorView& q, double t, MatrixOut G) const override;
  void hessian_contract(const VectorView& q, double t, const VectorView& mu,
                        MatrixOut H) const override;
  bool is_quadratic() const override { return on_.is_quadratic(); }
  void discrete_gradient(const VectorView& q1, const VectorView& q2, double t,
                         MatrixOut Gd) const override;
  void discrete_gradient_derivative(const VectorView& q1, const VectorView& q2, double t,
                                    const VectorView& mu, MatrixOut H) const override;
  void acceleration_bias(const VectorView& q, const VectorView& v, double t,
                         VectorOut bias) const override;
  bool is_unilateral() const override { return true; }
  double restitution(int) const override { return restitution_; }

 private:
  PointOnSurface on_;  // the row F(x(q)) and its derivatives, unsigned
  double side_;
  double restitution_;
};

}  // namespace hamilton
