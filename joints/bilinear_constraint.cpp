#include "bilinear_constraint.hpp"

#include <stdexcept>

namespace hamilton {

void BilinearConstraint::add_row(const AffineMap& a, const AffineMap& b, double target,
                                 std::string label) {
  if (a.local_size() != b.local_size())
    throw std::logic_error("BilinearConstraint: row maps of different sizes");
  const auto non_zeros = [this](const auto& M) {
    Span span{static_cast<int>(entries_.size()), 0};
    for (Index j = 0; j < M.cols(); ++j)
      for (Index i = 0; i < M.rows(); ++i)
        if (M(i, j) != 0.0) entries_.push_back({static_cast<int>(i), static_cast<int>(j), M(i, j)});
    span.end = static_cast<int>(entries_.size());
    return span;
  };
  Row row{a.c, b.c, target, {0, 0}, {0, 0}, {0, 0}, false};
  if (a.is_constant() || b.is_constant()) {
    // Linear: g = w . q + ca . cb - target with the constant gradient
    // w = cb^T La + ca^T Lb (one term zero): a third of the maps' non-zeros
    // for a spherical row (p_B - p_A) . e.
    row.linear = true;
    row.a = non_zeros(Eigen::RowVectorXd(b.c.transpose() * a.L + a.c.transpose() * b.L));
  } else {
    row.a = non_zeros(a.L);
    row.b = non_zeros(b.L);
    row.h = non_zeros(Matrix(a.L.transpose() * b.L + b.L.transpose() * a.L));
  }
  rows_.push_back(row);
  labels_.push_back(std::move(label));
}

Vector3 BilinearConstraint::value_of(const Vector3& c, Span L, const VectorView& q) const {
  Vector3 out = c;
  for (int k = L.begin; k < L.end; ++k) {
    const Entry& e = entries_[static_cast<std::size_t>(k)];
    out[e.i] += e.value * q[e.j];
  }
  return out;
}

void BilinearConstraint::evaluate(const VectorView& q, double, VectorOut g) const {
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    if (row.linear) {
      double value = row.ca.dot(row.cb);
      for (int k = row.a.begin; k < row.a.end; ++k) {
        const Entry& e = entries_[static_cast<std::size_t>(k)];
        value += e.value * q[e.j];
      }
      g[static_cast<Index>(r)] = value - row.target;
      continue;
    }
    g[static_cast<Index>(r)] =
        value_of(row.ca, row.a, q).dot(value_of(row.cb, row.b, q)) - row.target;
  }
}

void BilinearConstraint::jacobian(const VectorView& q, double, MatrixOut G) const {
  G.setZero();  // whole (contiguous), not row by row (strided)
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    const Index i = static_cast<Index>(r);
    if (row.linear) {
      for (int k = row.a.begin; k < row.a.end; ++k) {
        const Entry& e = entries_[static_cast<std::size_t>(k)];
        G(i, e.j) += e.value;
      }
      continue;
    }
    // d(a . b)/dq = b^T La + a^T Lb
    const Vector3 a = value_of(row.ca, row.a, q);
    const Vector3 b = value_of(row.cb, row.b, q);
    for (int k = row.a.begin; k < row.a.end; ++k) {
      const Entry& e = entries_[static_cast<std::size_t>(k)];
      G(i, e.j) += b[e.i] * e.value;
    }
    for (int k = row.b.begin; k < row.b.end; ++k) {
      const Entry& e = entries_[static_cast<std::size_t>(k)];
      G(i, e.j) += a[e.i] * e.value;
    }
  }
}

void BilinearConstraint::hessian_contract(const VectorView&, double, const VectorView& mu,
                                          MatrixOut H) const {
  H.setZero();
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const double m = mu[static_cast<Index>(r)];
    for (int k = rows_[r].h.begin; k < rows_[r].h.end; ++k) {
      const Entry& e = entries_[static_cast<std::size_t>(k)];
      H(e.i, e.j) += m * e.value;
    }
  }
}

void BilinearConstraint::acceleration_bias(const VectorView&, const VectorView& v, double,
                                           VectorOut bias) const {
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    const Vector3 zero = Vector3::Zero();
    bias[static_cast<Index>(r)] =
        row.h.begin == row.h.end ? 0.0
                                 : 2.0 * value_of(zero, row.a, v).dot(value_of(zero, row.b, v));
  }
}

}  // namespace hamilton
