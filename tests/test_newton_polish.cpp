// Newton's polish to the residual's floor (NewtonOptions::polish_to_floor):
// the result reports the residual of the last iterate the polish measured,
// not the one the solve converged at before it.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "hamilton/newton.hpp"

namespace hamilton {
namespace {

// R(y) = y^3 + y - 2 (root y = 1) with its Jacobian times 1.2: chord steps
// contract the residual by about 1/6, so the polish takes several. Records
// the last residual and term size it was asked for.
class SlowCubic final : public NewtonProblem {
 public:
  void evaluate(const Vector& y, Vector& R, Vector& S, JacobianMatrix* J) override {
    const double x = y[0];
    R[0] = x * x * x + x - 2.0;
    S[0] = std::abs(x * x * x) + std::abs(x) + 2.0;
    last_R = R[0];
    last_S = S[0];
    if (J) J->values()[0] = 1.2 * (3.0 * x * x + 1.0);
  }
  void increment_floor(const Vector&, Vector& floor) override { floor.setConstant(1e-12); }
  double last_R = 0.0, last_S = 0.0;
};

NewtonResult solve(bool to_floor, SlowCubic& problem, Vector& y) {
  JacobianMatrix J(1, {{0, 0}}, Storage::Dense);
  NewtonSolver solver(1);
  NewtonOptions o;
  o.polish_to_floor = to_floor;
  y = Vector::Constant(1, 1.5);
  return solver.solve(problem, J, y, o);
}

TEST(NewtonPolishToFloor, ReportsTheResidualItLastMeasured) {
  const double eps = std::numeric_limits<double>::epsilon();
  Vector y;
  SlowCubic plain_problem;
  const NewtonResult plain = solve(false, plain_problem, y);
  SlowCubic problem;
  const NewtonResult polished = solve(true, problem, y);
  ASSERT_EQ(plain.status, NewtonStatus::Converged);
  ASSERT_EQ(polished.status, NewtonStatus::Converged);
  EXPECT_GT(polished.iterations, plain.iterations);  // the polish took chord steps
  // The last evaluation's normalised residual, |R| / (S + 1e-8 S) for one row.
  const double measured =
      std::abs(problem.last_R) /
      (problem.last_S + (1e-8 * problem.last_S + std::numeric_limits<double>::min()));
  EXPECT_DOUBLE_EQ(polished.residual, measured);
  // Below where the plain solve converged, and (as its floor asks) within
  // a few eps: each chord step shrinks it about 6x.
  EXPECT_LT(polished.residual, plain.residual);
  EXPECT_LE(polished.residual, 8 * eps);
  EXPECT_NEAR(y[0], 1.0, 4 * eps);
}

}  // namespace
}  // namespace hamilton
