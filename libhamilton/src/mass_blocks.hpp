#pragma once
// A body's mass matrix by its non-zero blocks, for the reduced step's
// momentum rows and their Jacobian. A rigid body's director mass matrix is
// blockdiag(m, E) (x) I_3 and a point's m I_3: 3 x 3 blocks that are
// multiples of the identity, mostly zero (a rod's E is diagonal). Such a body
// is stored by its 3 x 3 blocks' scalars and worked on in 3-vectors; any
// other mass matrix by its scalar non-zeros. Per coefficient the sums run in
// the same order either way (over the block columns in turn).

#include <cmath>
#include <cstddef>
#include <vector>

#include "hamilton/types.hpp"

namespace hamilton {

class MassBlocks {
 public:
  struct Entry {
    int column;  // the block column's first coordinate (the body's own)
    double value;
  };
  struct Row {
    int row;  // the block row's first coordinate (the body's own)
    std::size_t first, last;
  };

  MassBlocks() = default;
  explicit MassBlocks(const Matrix& M) {
    const Index n = M.rows();
    size_ = n % 3 == 0 && n > 0 && identity_blocks(M) ? 3 : 1;
    for (Index i = 0; i < n; i += size_) {
      Row r{int(i), entries_.size(), 0};
      for (Index j = 0; j < n; j += size_)
        if (M(i, j) != 0.0) entries_.push_back({int(j), M(i, j)});
      r.last = entries_.size();
      rows_.push_back(r);
    }
  }

  /// 3: 3 x 3 blocks, multiples of the identity; 1: scalars.
  int block_size() const { return size_; }

  /// R = M (d - hv), S = |M| (|d| + |hv|) over the non-zeros (d, hv: the
  /// body's segments of the increment and of h v1; R, S the body's rows,
  /// every one set).
  template <class In, class Out>
  void set_rows(const In& d, const In& hv, Out&& R, Out&& S) const {
    if (size_ == 3) return set_rows_by<3>(d, hv, R, S);
    set_rows_by<1>(d, hv, R, S);
  }

  /// Y = M X (X, Y: the body's coordinates by columns).
  template <class In, class Out>
  void times(const In& X, Out&& Y) const {
    if (size_ == 3) return times_by<3>(X, Y);
    times_by<1>(X, Y);
  }

  /// Y += M X over X's first `cols` columns, rows and columns at `offset`
  /// of the system's coordinates (column by column in fixed sizes: Eigen's
  /// run-time 3-row blocks of a wide matrix cost several times their
  /// arithmetic).
  template <class In, class Out>
  void add_times(Index offset, const In& X, Index cols, Out&& Y) const {
    if (size_ == 3) return add_times_by<3>(offset, X, cols, Y);
    add_times_by<1>(offset, X, cols, Y);
  }

 private:
  // Every 3 x 3 block a multiple of the identity.
  static bool identity_blocks(const Matrix& M) {
    for (Index i = 0; i < M.rows(); i += 3)
      for (Index j = 0; j < M.cols(); j += 3) {
        const auto b = M.block<3, 3>(i, j);
        if (b != b(0, 0) * Matrix3::Identity()) return false;
      }
    return true;
  }

  template <int B, class In, class Out>
  void set_rows_by(const In& d, const In& hv, Out& R, Out& S) const {
    using V = Eigen::Matrix<double, B, 1>;
    for (const Row& r : rows_) {
      V rr = V::Zero(), ss = V::Zero();
      for (std::size_t x = r.first; x < r.last; ++x) {
        const Entry& e = entries_[x];
        const V dj = d.template segment<B>(e.column), hj = hv.template segment<B>(e.column);
        rr += e.value * (dj - hj);
        ss += std::abs(e.value) * (dj.cwiseAbs() + hj.cwiseAbs());
      }
      R.template segment<B>(r.row) = rr;
      S.template segment<B>(r.row) = ss;
    }
  }

  template <int B, class In, class Out>
  void add_times_by(Index offset, const In& X, Index cols, Out& Y) const {
    for (Index j = 0; j < cols; ++j)
      for (const Row& r : rows_)
        for (std::size_t x = r.first; x < r.last; ++x)
          Y.col(j).template segment<B>(offset + r.row) +=
              entries_[x].value * X.col(j).template segment<B>(offset + entries_[x].column);
  }

  template <int B, class In, class Out>
  void times_by(const In& X, Out& Y) const {
    for (const Row& r : rows_) {
      auto y = Y.template middleRows<B>(r.row);
      y.setZero();
      for (std::size_t x = r.first; x < r.last; ++x)
        y += entries_[x].value * X.template middleRows<B>(entries_[x].column);
    }
  }

  int size_ = 1;
  std::vector<Entry> entries_;
  std::vector<Row> rows_;
};

}  // namespace hamilton
