#include "non_negative_least_squares.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <vector>

namespace hamilton {

namespace {
// The least-squares solution of A_P z = b over the passive columns P.
Vector passive_solution(const Matrix& A, const Vector& b, const std::vector<char>& passive) {
  std::vector<int> cols;
  for (int j = 0; j < A.cols(); ++j)
    if (passive[static_cast<std::size_t>(j)]) cols.push_back(j);
  Matrix Ap(A.rows(), static_cast<int>(cols.size()));
  for (std::size_t k = 0; k < cols.size(); ++k) Ap.col(static_cast<int>(k)) = A.col(cols[k]);
  const Vector zp = Ap.colPivHouseholderQr().solve(b);
  Vector z = Vector::Zero(A.cols());
  for (std::size_t k = 0; k < cols.size(); ++k) z[cols[k]] = zp[static_cast<int>(k)];
  return z;
}
}  // namespace

Vector non_negative_least_squares(const Matrix& A, const Vector& b, double tolerance) {
  const int n = static_cast<int>(A.cols());
  Vector x = Vector::Zero(n);
  std::vector<char> passive(static_cast<std::size_t>(n), 0);
  // Each outer pass adds one column; the inner loop only removes. 3n passes
  // is Lawson and Hanson's practical bound.
  for (int pass = 0; pass < 3 * n; ++pass) {
    const Vector w = A.transpose() * (b - A * x);
    int enter = -1;
    double best = tolerance;
    for (int j = 0; j < n; ++j)
      if (!passive[static_cast<std::size_t>(j)] && w[j] > best) {
        best = w[j];
        enter = j;
      }
    if (enter < 0) break;  // optimal: no zero x_j would decrease the residual
    passive[static_cast<std::size_t>(enter)] = 1;
    for (int inner = 0; inner <= n; ++inner) {
      const Vector z = passive_solution(A, b, passive);
      // Step from x towards z as far as x stays non-negative.
      double alpha = 1.0;
      for (int j = 0; j < n; ++j)
        if (passive[static_cast<std::size_t>(j)] && z[j] <= 0.0) {
          const double drop = x[j] - z[j];
          alpha = drop > 0.0 ? std::min(alpha, x[j] / drop) : 0.0;
        }
      x += alpha * (z - x);
      if (alpha == 1.0) break;
      for (int j = 0; j < n; ++j)
        if (passive[static_cast<std::size_t>(j)] && x[j] <= 0.0) {
          passive[static_cast<std::size_t>(j)] = 0;
          x[j] = 0.0;
        }
    }
  }
  return x;
}

}  // namespace hamilton
