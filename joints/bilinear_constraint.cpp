#include "bilinear_constraint.hpp"

#include <stdexcept>

namespace hamilton {

void BilinearConstraint::add_row(const AffineMap& a, const AffineMap& b, double target,
                                 std::string label) {
  if (a.local_size() != b.local_size())
    throw std::logic_error("BilinearConstraint: row maps of different sizes");
  Row row{a,  b,  target, std::move(label), a.is_constant(), b.is_constant(), LocalMatrix(),
          {}, {}, {}};
  for (Index k = 0; k < a.local_size(); ++k) {
    if (!a.L.col(k).isZero(0.0)) row.a_cols.push_back(static_cast<int>(k));
    if (!b.L.col(k).isZero(0.0)) row.b_cols.push_back(static_cast<int>(k));
  }
  if (!row.a_constant && !row.b_constant) {
    row.H = a.L.transpose() * b.L;
    row.H += b.L.transpose() * a.L;
    for (Index j = 0; j < row.H.cols(); ++j)
      for (Index i = 0; i < row.H.rows(); ++i)
        if (row.H(i, j) != 0.0)
          row.h_entries.push_back({static_cast<int>(i), static_cast<int>(j), row.H(i, j)});
  }
  rows_.push_back(std::move(row));
}

Vector3 BilinearConstraint::value_of(const AffineMap& m, const std::vector<int>& cols,
                                     const VectorView& q) {
  Vector3 out = m.c;
  for (const int k : cols) out += m.L.col(k) * q[k];
  return out;
}

void BilinearConstraint::evaluate(const VectorView& q, double, VectorOut g) const {
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    g[static_cast<Index>(r)] =
        value_of(row.a, row.a_cols, q).dot(value_of(row.b, row.b_cols, q)) - row.target;
  }
}

void BilinearConstraint::jacobian(const VectorView& q, double, MatrixOut G) const {
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    const Index i = static_cast<Index>(r);
    // d(a . b)/dq = b^T La + a^T Lb
    G.row(i).setZero();
    const Vector3 a = value_of(row.a, row.a_cols, q);
    const Vector3 b = value_of(row.b, row.b_cols, q);
    for (const int k : row.a_cols) G(i, k) += b.dot(row.a.L.col(k));
    for (const int k : row.b_cols) G(i, k) += a.dot(row.b.L.col(k));
  }
}

void BilinearConstraint::hessian_contract(const VectorView&, double, const VectorView& mu,
                                          MatrixOut H) const {
  H.setZero();
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const double m = mu[static_cast<Index>(r)];
    for (const Row::Entry& e : rows_[r].h_entries) H(e.i, e.j) += m * e.value;
  }
}

void BilinearConstraint::acceleration_bias(const VectorView&, const VectorView& v, double,
                                           VectorOut bias) const {
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    bias[static_cast<Index>(r)] = row.H.size() > 0 ? 2.0 * row.a.rate(v).dot(row.b.rate(v)) : 0.0;
  }
}

}  // namespace hamilton
