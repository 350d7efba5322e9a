#pragma once
// Constraint rows that are dot products of affine maps of q,
//
//   g_r(q) = a_r(q) . b_r(q) - target_r,     a_r = La q + ca,  b_r = Lb q + cb,
//
// which is every joint of the standard library (docs/theory.md, rigid bodies in directors):
// a spherical row is (p_B - p_A) . e with a constant e, a revolute axis row
// z_A . x_B, a prismatic row (p_B - p_A) . x_A, a distance row r . r - L^2.
// Such rows are at most quadratic, so the midpoint gradient is a discrete
// gradient (is_quadratic() is true) and the Hessians are constant:
//
//   G_r = b^T La + a^T Lb,     d2g_r/dq2 = La^T Lb + Lb^T La,
//   acceleration bias v^T (d2g_r/dq2) v = 2 (La v) . (Lb v).
//
// The constant Hessians are formed once, at construction. Nothing in the
// per-step functions allocates (fixed-maximum Eigen types, kMaxJointLocal).
// A map touches few of the local coordinates (a body axis: 3 of 72 entries
// of L), so each row keeps only the non-zeros of its maps and of its Hessian,
// and the per-step functions visit only those (exact: the skipped terms are
// zeros). Dense fixed-maximum 24 x 24 Hessians per row had made a revolute
// joint 48 kB (80 MB for the 1000-link chain) and the step memory-bound.
// All rows' non-zeros sit in one array, the labels apart: the per-step
// functions read one contiguous run per joint, not three heap blocks a row.

#include <cmath>
#include <string>
#include <vector>

#include "affine_map.hpp"
#include "hamilton/constraint.hpp"
#include "hamilton/prefetch.hpp"

namespace hamilton {

class BilinearConstraint : public Constraint {
 public:
  int rows() const override { return static_cast<int>(rows_.size()); }
  std::string row_label(int r) const override { return labels_[static_cast<std::size_t>(r)]; }

  void evaluate(const VectorView& q, double t, VectorOut g) const override;
  void jacobian(const VectorView& q, double t, MatrixOut G) const override;
  void hessian_contract(const VectorView& q, double t, const VectorView& mu,
                        MatrixOut H) const override;
  double constant_terms(int r) const override {
    const Row& row = rows_[static_cast<std::size_t>(r)];
    return std::abs(row.ca.dot(row.cb)) + std::abs(row.target);
  }
  bool is_quadratic() const override { return true; }
  bool has_constant_hessian() const override { return true; }
  void prefetch_data() const override {
    prefetch(rows_);
    prefetch(entries_);
  }
  void acceleration_bias(const VectorView& q, const VectorView& v, double t,
                         VectorOut bias) const override;

 protected:
  using Constraint::Constraint;
  /// Appends the row a . b - target; a and b map the joint's local coordinates.
  void add_row(const AffineMap& a, const AffineMap& b, double target, std::string label);

 private:
  struct Entry {
    int i, j;
    double value;
  };
  /// A run [begin, end) of entries_.
  struct Span {
    int begin, end;
  };
  struct Row {
    Vector3 ca, cb;  ///< the maps' constant parts
    double target;
    /// The non-zeros of La, Lb (3 x local); for a linear row, a holds those
    /// of its constant gradient (1 x local) and b is empty.
    Span a, b;
    /// The non-zeros of the constant Hessian La^T Lb + Lb^T La; empty for a
    /// linear row.
    Span h;
    bool linear;  ///< a or b constant
  };
  /// L q + c from the non-zeros of L.
  Vector3 value_of(const Vector3& c, Span L, const VectorView& q) const;
  std::vector<Row> rows_;
  std::vector<Entry> entries_;  ///< every row's non-zeros, row by row
  std::vector<std::string> labels_;
};

}  // namespace hamilton
