#pragma once
// The separation of two points, each on a body or fixed in the world: the
// marker pair that point-to-point springs and dampers are written on.
//
// With the element's local coordinates q = (q_A, q_B) (a world end has none),
// point A at x_A = B_A(xi_A) q_A (or the fixed world point p_A), and likewise
// B, the separation is affine in q:
//
//   d = x_A - x_B = C q + d0,   C = [B_A, -B_B],   d0 = p_A - p_B (world ends only),
//
// so |d|^2 is quadratic in q: the invariant on which an energy- and
// momentum-conserving discrete gradient is built (docs/theory.md, why energy is exact).

#include <string>
#include <vector>

#include "hamilton/types.hpp"

namespace hamilton {

class Body;

/// One end: a point on a body, in the body's frame, or (body == nullptr) a
/// point fixed in the world, in world coordinates. Units: m.
struct Attachment {
  const Body* body = nullptr;
  Vector3 point = Vector3::Zero();
};

class PointPair {
 public:
  /// At most 12 coordinates per body (a director rigid body), so that C has
  /// fixed storage. Throws ModelError (naming `owner`) when both ends are in
  /// the world, both are on the same body, or a body is too large.
  PointPair(const std::string& owner, const Attachment& a, const Attachment& b);

  /// The bodies with coordinates, in local order (A first).
  const std::vector<const Body*>& bodies() const { return bodies_; }
  int size() const { return static_cast<int>(C_.cols()); }

  /// d = C q + d0.
  Vector3 separation(const VectorView& q) const { return C_ * q + d0_; }

  /// Fixed-size storage for the local maps: up to two rigid bodies.
  static constexpr int kMaxSize = 24;
  using Map = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxSize>;
  using LocalVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxSize, 1>;
  using LocalMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxSize, kMaxSize>;

  const Map& C() const { return C_; }
  /// C^T C: constant, kept so that Hessians need no product in the step.
  const LocalMatrix& CtC() const { return CtC_; }
  /// C^T y, the generalized force of a force y at A and -y at B.
  LocalVector transpose_times(const Vector3& y) const { return C_.transpose() * y; }

 private:
  std::vector<const Body*> bodies_;
  Map C_;
  Vector3 d0_ = Vector3::Zero();
  LocalMatrix CtC_;
};

}  // namespace hamilton
