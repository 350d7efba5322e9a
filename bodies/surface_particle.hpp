#pragma once
// A particle on a graph surface z = f(x, y), in minimal coordinates x = (x, y):
// the constraint is substituted, not appended. Its mass matrix depends on
// the configuration, M(x) = m (I + n n^T) with n = grad f, so it is not a
// hamilton::Body (whose mass matrix is constant); the minimal-coordinate
// ("implicit") scheme uses it. Requires a quadric surface (constant Hessian
// of f), which keeps the derivatives below exact.

#include <Eigen/Core>
#include <memory>

#include "hamilton/graph_surface.hpp"
#include "hamilton/types.hpp"

namespace hamilton {

class SurfaceParticle {
 public:
  using Vec2 = Eigen::Vector2d;
  using Mat2 = Eigen::Matrix2d;

  /// Throws ModelError unless mass > 0 and the surface is a quadric graph.
  SurfaceParticle(double mass, std::shared_ptr<const GraphSurface> surface);

  double mass() const { return mass_; }
  /// Inverse mass matrix W(x) = M(x)^-1 = (I - s n n^T) / m, s = 1 / (1 + n.n).
  Mat2 inverse_mass(const Vec2& x) const;
  /// dW/dx_k and d2W/(dx_k dx_l).
  Mat2 inverse_mass_derivative(const Vec2& x, int k) const;
  Mat2 inverse_mass_second_derivative(const Vec2& x, int k, int l) const;
  Mat2 mass_matrix(const Vec2& x) const;

  /// Embedding into Cartesian coordinates: (x, y, f(x, y)) and its rate.
  Vector3 position(const Vec2& x) const;
  Vector3 velocity(const Vec2& x, const Vec2& u) const;
  /// d(x, y, f)/d(x, y), 3 x 2, and the curvature of the embedding: d2f/dx2.
  Eigen::Matrix<double, 3, 2> embedding_jacobian(const Vec2& x) const;
  Mat2 surface_hessian() const { return hess_; }

 private:
  double mass_;
  std::shared_ptr<const GraphSurface> surface_;
  Mat2 hess_;  ///< constant for a quadric
};

}  // namespace hamilton
