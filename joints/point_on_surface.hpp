#pragma once
// A body point kept on a surface: one row g = F(x(xi)) = 0, x(xi) = B q.
// With a quadric F the row is quadratic in q, so the midpoint gradient is an
// exact discrete gradient and the end-point scheme keeps energy exactly
// (docs/theory.md, why energy is exact). A non-quadratic F (the torus) uses the Gonzalez
// discrete gradient of F taken in world space at the point,
//
//   Gd(q1, q2) = dF(x1, x2)^T B,  dF = grad F(xm) + r (x2 - x1)  (discrete_gradient.hpp),
//
// exact because Gd dq = dF . (x2 - x1) = F(x2) - F(x1). Taking it in x rather
// than in q keeps the correction a force at the point, along its motion, and
// independent of how the body's coordinates are scaled (directors vs
// positions); for a particle the two coincide.

#include <memory>

#include "hamilton/constraint.hpp"
#include "surface.hpp"

namespace hamilton {

class PointOnSurface final : public Constraint {
 public:
  PointOnSurface(std::string name, const Body& body, const Vector3& point_B,
                 std::shared_ptr<const Surface> surface);

  std::string_view type() const override { return "point_on_surface"; }
  int rows() const override { return 1; }
  std::string row_label(int) const override;
  const Surface& surface() const { return *surface_; }
  const Body& body() const { return *bodies().front(); }

  void evaluate(const VectorView& q, double t, VectorOut g) const override;
  void jacobian(const VectorView& q, double t, MatrixOut G) const override;
  void hessian_contract(const VectorView& q, double t, const VectorView& mu,
                        MatrixOut H) const override;
  bool is_quadratic() const override { return surface_->is_quadratic(); }
  /// A quadric's Hessian is constant, and x = B q is linear: so is the row's.
  bool has_constant_hessian() const override { return surface_->is_quadratic(); }
  void discrete_gradient(const VectorView& q1, const VectorView& q2, double t,
                         MatrixOut Gd) const override;
  void discrete_gradient_derivative(const VectorView& q1, const VectorView& q2, double t,
                                    const VectorView& mu, MatrixOut H) const override;
  void acceleration_bias(const VectorView& q, const VectorView& v, double t,
                         VectorOut bias) const override;
  /// Declares the body and the surface's graph form, for the baselines.
  const ParticleOnSurface* particle_on_surface() const override { return &capability_; }

 private:
  /// 3 x local_size, at most 12 columns (a rigid body): fixed storage, so
  /// products with it need no heap.
  using PointMap = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 12>;
  PointMap B_;  ///< x = B q
  /// B_ when it is 3 x 3 (a particle): products with a fixed-size matrix
  /// unroll, where the run-time-sized ones cost several times the arithmetic.
  /// Empty (particle_ false) otherwise.
  Matrix3 B3_ = Matrix3::Zero();
  bool particle_ = false;
  /// B_ is the identity (a particle's position): x = q, no product (the
  /// same values: 1 x + 0 y + 0 z is x).
  bool identity_ = false;
  Vector3 point(const VectorView& q) const {
    if (identity_) return q.head<3>();
    if (particle_) return B3_ * q.head<3>();
    return B_ * q;
  }
  std::shared_ptr<const Surface> surface_;
  ParticleOnSurface capability_;
};

}  // namespace hamilton
