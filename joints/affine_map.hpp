#pragma once
// A 3-vector that is an affine function of a joint's local coordinates,
//   a(q) = L q + c,
// with L 3 x local_size. Every point and axis of a joint frame is one (the
// bodies' point maps are linear, docs/theory.md, rigid bodies in directors), so every joint row
// built from dot products of them is at most quadratic in q.
//
// L has a fixed maximum of 24 columns (two rigid bodies): products with it
// live on the stack, so the per-step evaluations allocate nothing.

#include "hamilton/types.hpp"

namespace hamilton {

/// Local coordinates of a joint between two rigid bodies (2 x 12).
inline constexpr int kMaxJointLocal = 24;

using JointMap = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxJointLocal>;

struct AffineMap {
  JointMap L;  ///< 3 x local_size
  Vector3 c = Vector3::Zero();

  static AffineMap constant(const Vector3& value, Index local_size) {
    return {JointMap::Zero(3, local_size), value};
  }
  Index local_size() const { return L.cols(); }
  bool is_constant() const { return L.isZero(0.0); }

  /// a(q)
  Vector3 value(const VectorView& q) const { return c + times(q); }
  /// da/dt = L v (c is constant)
  Vector3 rate(const VectorView& v) const { return times(v); }
  /// L x. The local sizes of one and two rigid bodies (12, 24) take
  /// fixed-size products: Eigen's product for a run-time size goes through
  /// its general matrix-vector kernel (a joint damper calls this four times
  /// per evaluation).
  Vector3 times(const VectorView& x) const {
    if (L.cols() == 24) return fixed<24>(x);
    if (L.cols() == 12) return fixed<12>(x);
    return L.lazyProduct(x);
  }

  AffineMap operator-(const AffineMap& other) const { return {L - other.L, c - other.c}; }
  AffineMap operator+(const AffineMap& other) const { return {L + other.L, c + other.c}; }

 private:
  template <int N>
  Vector3 fixed(const VectorView& x) const {
    return Eigen::Map<const Eigen::Matrix<double, 3, N>>(L.data()).lazyProduct(x.head<N>());
  }
};

}  // namespace hamilton
