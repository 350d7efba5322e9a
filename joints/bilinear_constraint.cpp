#include "bilinear_constraint.hpp"

#include <stdexcept>

namespace hamilton {

namespace {
using LocalRow = Eigen::Matrix<double, 1, Eigen::Dynamic, Eigen::RowMajor, 1, kMaxJointLocal>;
}  // namespace

void BilinearConstraint::add_row(const AffineMap& a, const AffineMap& b, double target,
                                 std::string label) {
  if (a.local_size() != b.local_size())
    throw std::logic_error("BilinearConstraint: row maps of different sizes");
  Row row{a, b, target, std::move(label), a.is_constant(), b.is_constant(), LocalMatrix()};
  if (!row.a_constant && !row.b_constant) {
    row.H = a.L.transpose() * b.L;
    row.H += b.L.transpose() * a.L;
  }
  rows_.push_back(std::move(row));
}

void BilinearConstraint::evaluate(const VectorView& q, double, VectorOut g) const {
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    g[static_cast<Index>(r)] = row.a.value(q).dot(row.b.value(q)) - row.target;
  }
}

void BilinearConstraint::jacobian(const VectorView& q, double, MatrixOut G) const {
  LocalRow Gr(1, G.cols());
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    // d(a . b)/dq = b^T La + a^T Lb
    Gr.setZero();
    if (!row.a_constant) Gr.noalias() += row.b.value(q).transpose() * row.a.L;
    if (!row.b_constant) Gr.noalias() += row.a.value(q).transpose() * row.b.L;
    G.row(static_cast<Index>(r)) = Gr;
  }
}

void BilinearConstraint::hessian_contract(const VectorView&, double, const VectorView& mu,
                                          MatrixOut H) const {
  H.setZero();
  for (std::size_t r = 0; r < rows_.size(); ++r)
    if (rows_[r].H.size() > 0) H += mu[static_cast<Index>(r)] * rows_[r].H;
}

void BilinearConstraint::acceleration_bias(const VectorView&, const VectorView& v, double,
                                           VectorOut bias) const {
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    bias[static_cast<Index>(r)] = row.H.size() > 0 ? 2.0 * row.a.rate(v).dot(row.b.rate(v)) : 0.0;
  }
}

}  // namespace hamilton
