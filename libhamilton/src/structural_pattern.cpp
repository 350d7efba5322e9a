#include "structural_pattern.hpp"

#include <random>

namespace hamilton {

BlockMask nonzero_mask(const MatrixView& m) {
  BlockMask mask(static_cast<std::size_t>(m.rows() * m.cols()));
  for (Index i = 0; i < m.rows(); ++i)
    for (Index j = 0; j < m.cols(); ++j)
      mask[static_cast<std::size_t>(i * m.cols() + j)] = m(i, j) != 0.0;
  return mask;
}

BlockMask transposed_mask(const BlockMask& mask, int rows, int cols) {
  if (mask.empty()) return mask;
  BlockMask t(mask.size());
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j)
      t[static_cast<std::size_t>(j * rows + i)] = mask[static_cast<std::size_t>(i * cols + j)];
  return t;
}

ConstraintPattern constraint_pattern(const Constraint& c) {
  if (!c.is_quadratic()) return {};
  const int r = c.rows(), k = c.local_size();
  std::mt19937 random(20261214);  // fixed: the same pattern every run
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Matrix G(r, k), H(k, k);
  Matrix G_any = Matrix::Zero(r, k), H_any = Matrix::Zero(k, k);
  Vector q(k), mu = Vector::Zero(r);
  for (int probe = 0; probe < 2; ++probe) {
    for (Index i = 0; i < k; ++i) q[i] = uniform(random);
    c.jacobian(q, 0.0, G);
    G_any += G.cwiseAbs();
    for (int row = 0; row < r; ++row) {  // one Hessian per row: no cancellation between rows
      mu.setZero();
      mu[row] = 1.0;
      c.hessian_contract(q, 0.0, mu, H);
      H_any += H.cwiseAbs();
    }
  }
  return {nonzero_mask(G_any), nonzero_mask(H_any)};
}

}  // namespace hamilton
