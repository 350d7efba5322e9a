#pragma once
// A 3-vector that is an affine function of a joint's local coordinates,
//   a(q) = L q + c,
// with L 3 x local_size. Every point and axis of a joint frame is one (the
// bodies' point maps are linear, docs/theory.md, rigid bodies in directors), so every joint row
// built from dot products of them is at most quadratic in q.
//
// L has a fixed maximum of 24 columns (two rigid bodies): products with it
// live on the stack, so the per-step evaluations allocate nothing.

#include <array>
#include <utility>

#include "hamilton/types.hpp"

namespace hamilton {

/// Local coordinates of a joint between two rigid bodies (2 x 12).
inline constexpr int kMaxJointLocal = 24;

using JointMap = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxJointLocal>;

struct AffineMap {
  JointMap L;  ///< 3 x local_size
  Vector3 c = Vector3::Zero();

  AffineMap() = default;
  AffineMap(JointMap L_, const Vector3& c_) : L(std::move(L_)), c(c_) { index_blocks(); }

  static AffineMap constant(const Vector3& value, Index local_size) {
    return {JointMap::Zero(3, local_size), value};
  }
  Index local_size() const { return L.cols(); }
  bool is_constant() const { return L.isZero(0.0); }

  /// a(q)
  Vector3 value(const VectorView& q) const { return c + times(q); }
  /// da/dt = L v (c is constant)
  Vector3 rate(const VectorView& v) const { return times(v); }
  /// L x. A map of scaled 3 x 3 identities (index_blocks()) sums a few
  /// scaled 3-vectors of x; otherwise the local sizes of one and two rigid
  /// bodies (12, 24) take fixed-size products: Eigen's product for a
  /// run-time size goes through its general matrix-vector kernel.
  Vector3 times(const VectorView& x) const {
    if (blocks_ >= 0) {
      Vector3 out = Vector3::Zero();
      for (int b = 0; b < blocks_; ++b) out += block_weight_[b] * x.segment<3>(block_column_[b]);
      return out;
    }
    return dense_times(x);
  }
  /// out += L^T y (local_size entries).
  void add_transpose_times(const Vector3& y, VectorOut out) const {
    if (blocks_ >= 0) {
      for (int b = 0; b < blocks_; ++b) out.segment<3>(block_column_[b]) += block_weight_[b] * y;
      return;
    }
    for (Index j = 0; j < L.cols(); ++j) out[j] += L.col(j).dot(y);
  }
  /// Finds whether every 3-column block of L is a multiple of the identity
  /// (a rigid body's point and direction maps are [I, r_1 I, r_2 I, r_3 I]
  /// and [0, n_1 I, n_2 I, n_3 I], docs/theory.md): times() then reads only
  /// the non-zero blocks' weights. Call it again after changing L.
  void index_blocks() {
    blocks_ = -1;
    if (L.cols() % 3 != 0 || L.cols() > kMaxJointLocal) return;
    int n = 0;
    for (Index j = 0; j < L.cols(); j += 3) {
      const auto blk = L.middleCols<3>(j);
      const double w = blk(0, 0);
      if (!(blk - w * Matrix3::Identity()).isZero(0.0)) return;
      if (w == 0.0) continue;
      block_column_[std::size_t(n)] = int(j);
      block_weight_[std::size_t(n)] = w;
      ++n;
    }
    blocks_ = n;
  }

  /// H += scale (L^T M + M^T L) for this map's L and b's M: the constant
  /// Hessian of a(q) . b(q), by blocks when both have them.
  void add_product_hessian(const AffineMap& b, double scale, MatrixOut H) const {
    if (blocks_ < 0 || b.blocks_ < 0) {
      H.noalias() += scale * (L.transpose() * b.L + b.L.transpose() * L);
      return;
    }
    for (int i = 0; i < blocks_; ++i)
      for (int j = 0; j < b.blocks_; ++j) {
        const double w = scale * block_weight_[i] * b.block_weight_[j];
        const int ci = block_column_[i], cj = b.block_column_[j];
        for (int d = 0; d < 3; ++d) {
          H(ci + d, cj + d) += w;
          H(cj + d, ci + d) += w;
        }
      }
  }

  AffineMap operator-(const AffineMap& other) const { return {L - other.L, c - other.c}; }
  AffineMap operator+(const AffineMap& other) const { return {L + other.L, c + other.c}; }

 private:
  // (out of line, so that times() stays small enough for GCC to inline
  // into the frames' and joint coordinates' products: a call per product
  // was 10% of the Panda's step)
  [[gnu::noinline]] Vector3 dense_times(const VectorView& x) const {
    if (L.cols() == 24) return fixed<24>(x);
    if (L.cols() == 12) return fixed<12>(x);
    return L.lazyProduct(x);
  }
  template <int N>
  Vector3 fixed(const VectorView& x) const {
    return Eigen::Map<const Eigen::Matrix<double, 3, N>>(L.data()).lazyProduct(x.head<N>());
  }
  // L's non-zero blocks, when all are scaled identities: -1 when not.
  int blocks_ = -1;
  std::array<int, kMaxJointLocal / 3> block_column_{};
  std::array<double, kMaxJointLocal / 3> block_weight_{};
};

}  // namespace hamilton
