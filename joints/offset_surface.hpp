#pragma once
// The surface at a signed distance `offset` from another one: the level set
//
//   F(x) = d(x) - offset = 0,
//
// d the signed distance from x to the base surface S (positive on its F_S > 0
// side). What a sphere's centre must stay on to touch S (offset = +-r), and
// the gap of a sphere against a curved surface in m: d has no closed form for
// the paraboloid, so its closest point p is found by Newton on
//
//   p - x + lambda grad F_S(p) = 0,   F_S(p) = 0
//
// (the stationary points of |p - x|^2 on S), started from x itself (the first
// iterate is the projection x - F_S grad F_S / |grad F_S|^2) and converged to
// round-off. Then, with n = grad F_S(p) / |grad F_S(p)| the unit normal there,
//
//   d = n . (x - p),   grad d = n,   hess d = K (I + d K)^-1,
//   K = P hess F_S(p) P / |grad F_S(p)|,   P = I - n n^T,
//
// K the shape operator of S at p (x = p + d n: a tangential move dp of the
// foot moves x by (I + d K) dp and turns n by K dp). Valid while the closest
// point is unique: inside the surface's focal distance, 1 + d k_i > 0 for
// its principal curvatures k_i (a sphere of radius r in a bowl: r below the
// bowl's smallest radius of curvature). Not quadratic: a contact on it uses
// the Gonzalez discrete gradient (point_on_surface.hpp).

#include <memory>

#include "surface.hpp"

namespace hamilton {

class OffsetSurface final : public Surface {
 public:
  OffsetSurface(std::shared_ptr<const Surface> base, double offset);

  /// The foot of x on the base surface and what follows from it.
  struct Foot {
    Vector3 point;          ///< p on the base surface (m)
    Vector3 normal;         ///< grad F_S(p) / |grad F_S(p)|
    double distance = 0.0;  ///< d(x), signed (m)
  };
  /// Never throws: a Newton solve that has not converged after
  /// kMaxIterations returns its last iterate (only far beyond the focal
  /// distance, where d is not smooth anyway).
  Foot foot(const Vector3& x) const;

  /// hess d at the point whose foot is f.
  Matrix3 distance_hessian(const Foot& f) const;

  const Surface& base() const { return *base_; }
  double offset() const { return offset_; }

  std::string describe() const override;
  double value(const Vector3& x) const override { return foot(x).distance - offset_; }
  Vector3 gradient(const Vector3& x) const override { return foot(x).normal; }
  Matrix3 hessian(const Vector3& x) const override { return distance_hessian(foot(x)); }
  bool is_quadratic() const override { return false; }
  double length_scale() const override { return base_->length_scale(); }

 private:
  static constexpr int kMaxIterations = 50;
  std::shared_ptr<const Surface> base_;
  double offset_;
};

}  // namespace hamilton
