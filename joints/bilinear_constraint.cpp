#include "bilinear_constraint.hpp"

#include <stdexcept>

namespace hamilton {

void BilinearConstraint::add_row(const AffineMap& a, const AffineMap& b, double target,
                                 std::string label) {
  if (a.local_size() != b.local_size())
    throw std::logic_error("BilinearConstraint: row maps of different sizes");
  Row row{a.c, b.c, target, std::move(label), {}, {}, {}};
  const auto non_zeros = [](const auto& M, std::vector<Row::Entry>& out) {
    for (Index j = 0; j < M.cols(); ++j)
      for (Index i = 0; i < M.rows(); ++i)
        if (M(i, j) != 0.0) out.push_back({static_cast<int>(i), static_cast<int>(j), M(i, j)});
  };
  non_zeros(a.L, row.a_entries);
  non_zeros(b.L, row.b_entries);
  if (!a.is_constant() && !b.is_constant()) {
    const Matrix H = a.L.transpose() * b.L + b.L.transpose() * a.L;
    non_zeros(H, row.h_entries);
  }
  rows_.push_back(std::move(row));
}

Vector3 BilinearConstraint::value_of(const Vector3& c, const std::vector<Row::Entry>& L,
                                     const VectorView& q) {
  Vector3 out = c;
  for (const Row::Entry& e : L) out[e.i] += e.value * q[e.j];
  return out;
}

void BilinearConstraint::evaluate(const VectorView& q, double, VectorOut g) const {
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    g[static_cast<Index>(r)] =
        value_of(row.ca, row.a_entries, q).dot(value_of(row.cb, row.b_entries, q)) - row.target;
  }
}

void BilinearConstraint::jacobian(const VectorView& q, double, MatrixOut G) const {
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    const Index i = static_cast<Index>(r);
    // d(a . b)/dq = b^T La + a^T Lb
    G.row(i).setZero();
    const Vector3 a = value_of(row.ca, row.a_entries, q);
    const Vector3 b = value_of(row.cb, row.b_entries, q);
    for (const Row::Entry& e : row.a_entries) G(i, e.j) += b[e.i] * e.value;
    for (const Row::Entry& e : row.b_entries) G(i, e.j) += a[e.i] * e.value;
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
    const Vector3 zero = Vector3::Zero();
    bias[static_cast<Index>(r)] =
        row.h_entries.empty()
            ? 0.0
            : 2.0 * value_of(zero, row.a_entries, v).dot(value_of(zero, row.b_entries, v));
  }
}

}  // namespace hamilton
