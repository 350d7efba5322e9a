// The small dense LU (libhamilton/src/small_dense_lu.hpp) against the general
// path it replaces up to kSmallDenseLuLimit, Eigen's PartialPivLU: the same
// pivots and solutions on random matrices and on saddle-point matrices
// (a zero block on the diagonal: every column past the first pivots), and
// the residual A x - b at round-off; through JacobianMatrix, the same
// solution as a dense matrix above the limit (Eigen's path) holding the
// same system in a block of its own.

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <random>

#include "hamilton/jacobian_matrix.hpp"
#include "small_dense_lu.hpp"

namespace hamilton {
namespace {

// A saddle-point matrix [M G^T; G 0] with m constraint rows, scaled rows
// (units differ by 1e3..1e-3), or a plain random one for m = 0.
Matrix test_matrix(int n, int m, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Matrix A(n, n);
  for (Index j = 0; j < n; ++j)
    for (Index i = 0; i < n; ++i) A(i, j) = u(rng);
  if (m > 0) {
    const int k = n - m;
    A.topLeftCorner(k, k) =
        A.topLeftCorner(k, k) * A.topLeftCorner(k, k).transpose() + Matrix::Identity(k, k);
    A.topRightCorner(k, m) = A.bottomLeftCorner(m, k).transpose();
    A.bottomRightCorner(m, m).setZero();
    A.bottomRows(m) *= 1e3;
    A.rightCols(m) *= 1e-3;
  }
  return A;
}

double relative_residual(const Matrix& A, const Vector& x, const Vector& b) {
  return (A * x - b).lpNorm<Eigen::Infinity>() /
         (A.cwiseAbs() * x.cwiseAbs() + b.cwiseAbs()).maxCoeff();
}

TEST(SmallDenseLU, SameFactorsAndSolutionsAsEigensPartialPivLU) {
  std::mt19937 rng(7);
  const double eps = std::numeric_limits<double>::epsilon();
  for (int n = 1; n <= kSmallDenseLuLimit; ++n)
    for (int m : {0, 1, n / 3}) {
      if (m >= n) continue;
      for (int trial = 0; trial < 5; ++trial) {
        const Matrix A = test_matrix(n, m, rng);
        const Vector b = Vector::Random(n);
        SmallDenseLU lu(n);
        std::copy(A.data(), A.data() + A.size(), lu.data());
        lu.factorize();
        const Eigen::PartialPivLU<Matrix> general(A);
        const Matrix factors = Eigen::Map<const Matrix>(lu.data(), n, n);
        SCOPED_TRACE(testing::Message() << "n " << n << ", m " << m << ", trial " << trial);
        // Same algorithm, same pivots: the factors agree to round-off.
        EXPECT_LE((factors - general.matrixLU()).lpNorm<Eigen::Infinity>(),
                  100 * eps * general.matrixLU().lpNorm<Eigen::Infinity>());
        Vector x = b;
        lu.solve_in_place(x.data());
        const Vector x_general = general.solve(b);
        EXPECT_LE((x - x_general).lpNorm<Eigen::Infinity>(),
                  1e-10 * x_general.lpNorm<Eigen::Infinity>());
        EXPECT_LE(relative_residual(A, x, b), 100 * eps);
        const auto d = general.matrixLU().diagonal().cwiseAbs();
        EXPECT_NEAR(lu.pivot_ratio(), d.minCoeff() / d.maxCoeff(), 1e-12);
      }
    }
}

TEST(SmallDenseLU, ZeroPivotColumnGivesPivotRatioZero) {
  Matrix A(3, 3);
  A << 1, 0, 2, 3, 0, 1, 0, 0, 5;  // column 1 is zero
  SmallDenseLU lu(3);
  std::copy(A.data(), A.data() + A.size(), lu.data());
  lu.factorize();
  EXPECT_EQ(lu.pivot_ratio(), 0.0);
}

// Dense storage of every pair (row, column) of n unknowns.
std::vector<std::pair<int, int>> full_pattern(int n) {
  std::vector<std::pair<int, int>> e;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) e.emplace_back(i, j);
  return e;
}

void fill(JacobianMatrix& J, const Matrix& A) {
  J.set_zero();
  for (Index j = 0; j < A.cols(); ++j)
    for (Index i = 0; i < A.rows(); ++i) J.values()[J.slot(int(i), int(j))] = A(i, j);
}

TEST(SmallDenseLU, JacobianMatrixMatchesTheGeneralDensePath) {
  std::mt19937 rng(11);
  const int big = kSmallDenseLuLimit + 4;  // Eigen's PartialPivLU serves this one
  for (int n : {2, 4, 5, 9, kSmallDenseLuLimit}) {
    const Matrix A = test_matrix(n, 1, rng);
    const Vector b = Vector::Random(n);
    JacobianMatrix small(n, full_pattern(n), Storage::Dense);
    fill(small, A);
    Vector x(n);
    ASSERT_EQ(small.factorize_and_solve(b, x), FactorStatus::Ok);
    // The same system in the leading block of a larger one, identity below.
    Matrix A_big = Matrix::Identity(big, big);
    A_big.topLeftCorner(n, n) = A;
    Vector b_big = Vector::Zero(big);
    b_big.head(n) = b;
    JacobianMatrix general(big, full_pattern(big), Storage::Dense);
    fill(general, A_big);
    Vector x_big(big);
    ASSERT_EQ(general.factorize_and_solve(b_big, x_big), FactorStatus::Ok);
    SCOPED_TRACE(testing::Message() << "n " << n);
    EXPECT_LE((x - x_big.head(n)).lpNorm<Eigen::Infinity>(), 1e-10 * x.lpNorm<Eigen::Infinity>());
    EXPECT_LE(relative_residual(A, x, b), 1e-13);
  }
}

TEST(SmallDenseLU, JacobianMatrixReportsSingularAndNonFinite) {
  JacobianMatrix J(3, full_pattern(3), Storage::Dense);
  Matrix A(3, 3);
  A << 1, 2, 3, 2, 4, 6, 0, 1, 1;  // rows 0 and 1 dependent
  fill(J, A);
  EXPECT_EQ(J.factorize(), FactorStatus::Singular);
  A(2, 2) = std::numeric_limits<double>::quiet_NaN();
  fill(J, A);
  EXPECT_EQ(J.factorize(), FactorStatus::NonFinite);
  A(2, 2) = std::numeric_limits<double>::infinity();
  fill(J, A);
  EXPECT_EQ(J.factorize(), FactorStatus::NonFinite);
}

}  // namespace
}  // namespace hamilton
