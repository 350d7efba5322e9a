// Non-negative least squares (libhamilton/src/non_negative_least_squares.*)
// against a closed form and against enumeration: for a few columns the
// minimum over x >= 0 is the best of the unconstrained least-squares
// solutions on every support whose solution is non-negative (the optimum's
// support is one of them), a method that shares nothing with the active set.

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <random>

#include "src/non_negative_least_squares.hpp"

namespace hamilton {
namespace {

TEST(NonNegativeLeastSquares, IdentityClipsTheNegativeComponents) {
  const Matrix A = Matrix::Identity(3, 3);
  const Vector b = (Vector(3) << 1.0, -2.0, 3.0).finished();
  const Vector x = non_negative_least_squares(A, b, 1e-14);
  EXPECT_EQ(x, (Vector(3) << 1.0, 0.0, 3.0).finished());
}

// Four dependent columns on three dimensions (a box's corners): a
// non-negative split of b = A (1, 1, 1, 1) exists, so the residual is zero.
TEST(NonNegativeLeastSquares, DependentColumnsFindASplitWithNoNegativePart) {
  Matrix A(3, 4);
  A << 1, 1, 1, 1,           //
      0.2, -0.2, 0.2, -0.2,  //
      0.1, 0.1, -0.1, -0.1;
  const Vector b = A * Vector::Ones(4);
  const Vector x = non_negative_least_squares(A, b, 1e-14);
  EXPECT_GE(x.minCoeff(), 0.0);
  EXPECT_LT((A * x - b).norm(), 1e-14);
  // The same b from a split with a pulling part: still a pushing split.
  const Vector pull = (Vector(4) << 2.0, 0.0, 0.0, -1.0).finished() + Vector::Ones(4);
  EXPECT_LT((A * non_negative_least_squares(A, A * pull, 1e-14) - A * pull).norm(), 1e-14);
}

TEST(NonNegativeLeastSquares, RandomProblemsMatchEnumerationOfSupports) {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 200; ++trial) {
    const int m = 2 + trial % 5, n = 1 + trial % 6;
    Matrix A(m, n);
    Vector b(m);
    for (int i = 0; i < m; ++i) {
      b[i] = normal(rng);
      for (int j = 0; j < n; ++j) A(i, j) = normal(rng);
    }
    const Vector x = non_negative_least_squares(A, b, 1e-12);
    double best = b.squaredNorm();  // x = 0
    for (int mask = 1; mask < (1 << n); ++mask) {
      Matrix As(m, __builtin_popcount(static_cast<unsigned>(mask)));
      for (int j = 0, k = 0; j < n; ++j)
        if (mask & (1 << j)) As.col(k++) = A.col(j);
      const Vector z = As.colPivHouseholderQr().solve(b);
      if (z.minCoeff() >= 0.0) best = std::min(best, (As * z - b).squaredNorm());
    }
    ASSERT_GE(x.minCoeff(), 0.0) << "trial " << trial;
    EXPECT_NEAR((A * x - b).squaredNorm(), best, 1e-12 * (1.0 + best)) << "trial " << trial;
  }
}

}  // namespace
}  // namespace hamilton
