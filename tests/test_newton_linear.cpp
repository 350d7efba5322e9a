// Newton's linear-convergence stop (NewtonOptions::linear_rate) and the
// reduced step's exact Jacobian it switches on: on a scalar equation whose
// Jacobian is off by a factor, and on the rod chains at the steps where
// the reduced step's default Jacobian (the eliminated rows' Hessians left
// out) converged at a rate of 0.5 and ran out of iterations. And on the
// same equation, the residual Newton reports after its polish to the
// residual's floor (NewtonOptions::polish_to_floor).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "hamilton/hamilton_scheme.hpp"
#include "hamilton/newton.hpp"
#include "hamilton/reduced_scheme.hpp"
#include "support/bilateral_model.hpp"

namespace hamilton {
namespace {

// R(y) = y^3 + y - 2 (root y = 1), its Jacobian 3 y^2 + 1 times `factor`:
// a chord on factor 2 converges linearly at rate 1/2 whatever the refresh.
// Records the last residual and term size it was asked for.
class Cubic final : public NewtonProblem {
 public:
  explicit Cubic(double factor) : factor_(factor) {}
  void evaluate(const Vector& y, Vector& R, Vector& S, JacobianMatrix* J) override {
    const double x = y[0];
    R[0] = x * x * x + x - 2.0;
    S[0] = std::abs(x * x * x) + std::abs(x) + 2.0;
    last_R = R[0];
    last_S = S[0];
    if (J) J->values()[0] = factor_ * (3.0 * x * x + 1.0);
  }
  void increment_floor(const Vector&, Vector& floor) override { floor.setConstant(1e-12); }
  double last_R = 0.0, last_S = 0.0;

 private:
  double factor_;
};

// From y = 1.5: the exact Jacobian's steps shrink the normalised residual
// by 0.30, then 0.09 (from y = 3 its first three, 0.76, 0.50, 0.24, would
// trip a rate of 0.2: the stop is a hint to change the matrix, not a failure).
NewtonResult solve_cubic(Cubic& problem, double linear_rate, Vector& y,
                         bool polish_to_floor = false) {
  JacobianMatrix J(1, {{0, 0}}, Storage::Dense);
  NewtonSolver solver(1);
  NewtonOptions o;
  o.linear_rate = linear_rate;
  o.polish_to_floor = polish_to_floor;
  y = Vector::Constant(1, 1.5);
  return solver.solve(problem, J, y, o);
}

NewtonResult solve_cubic(double factor, double linear_rate, Vector& y) {
  Cubic problem(factor);
  return solve_cubic(problem, linear_rate, y);
}

TEST(NewtonLinearStop, StopsWhereTheJacobianLimitsTheRate) {
  Vector y;
  // Rate 1/2 from the start: three fresh steps slower than 0.2, then the stop.
  const NewtonResult slow = solve_cubic(2.0, 0.2, y);
  EXPECT_EQ(slow.status, NewtonStatus::Linear);
  EXPECT_EQ(slow.iterations, NewtonSolver::kLinearSteps);
  EXPECT_EQ(slow.jacobian_evaluations, NewtonSolver::kLinearSteps);
  // Off (the default): the iteration cap, 25 halvings short of round-off.
  EXPECT_EQ(solve_cubic(2.0, 0.0, y).status, NewtonStatus::NotConverged);
  // The exact Jacobian converges quadratically to the root; the stop never fires.
  const NewtonResult exact = solve_cubic(1.0, 0.2, y);
  EXPECT_EQ(exact.status, NewtonStatus::Converged);
  EXPECT_NEAR(y[0], 1.0, 4 * std::numeric_limits<double>::epsilon());
  EXPECT_LE(exact.iterations, 10);  // chord steps while they shrink it by 0.1
}

// A Jacobian 1.2 times the derivative: chord steps contract the residual
// by about 1/6, so the polish to the floor takes several after the solve
// converged; the result reports the residual of the last iterate the
// polish measured, not the one the solve converged at before it.
TEST(NewtonPolishToFloor, ReportsTheResidualItLastMeasured) {
  const double eps = std::numeric_limits<double>::epsilon();
  Vector y;
  Cubic plain_problem(1.2), problem(1.2);
  const NewtonResult plain = solve_cubic(plain_problem, 0.0, y);
  const NewtonResult polished = solve_cubic(problem, 0.0, y, true);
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

struct ChainRun {
  bool completed = true;
  std::string reason;
  double energy = 0;      // max |E - E0| / energy scale, reduced step
  double difference = 0;  // max |q_reduced - q_augmented| / max |q|
  long iterations_reduced = 0, iterations_augmented = 0;
};

// The reduced step at its default options against the augmented step, side
// by side over `steps` steps of h.
ChainRun run_chain(const std::string& model, double h, int steps,
                   ReducedOptions options = ReducedOptions{}) {
  const Model m = bilateral_model(std::string(HAMILTON_MODELS_DIR) + "/" + model);
  const System& sys = m.system;
  HamiltonScheme augmented(sys, HamiltonOptions{});
  ReducedScheme reduced(sys, options);
  augmented.initialize(m.initial.state);
  reduced.initialize(m.initial.state);
  const double E0 = sys.energy(m.initial.state.q, m.initial.state.v);
  ChainRun c;
  double size = 0;
  for (int k = 0; k < steps; ++k) {
    const StepReport rr = reduced.advance(h);
    const StepReport ra = augmented.advance(h);
    if (!rr.ok() || !ra.ok()) {
      c.completed = false;
      c.reason = "step " + std::to_string(k) + ": " + (rr.ok() ? ra.reason : rr.reason);
      return c;
    }
    c.iterations_reduced += rr.newton_iterations;
    c.iterations_augmented += ra.newton_iterations;
    const State& r = reduced.state();
    const State& a = augmented.state();
    size = std::max(size, a.q.cwiseAbs().maxCoeff());
    c.difference = std::max(c.difference, (r.q - a.q).cwiseAbs().maxCoeff());
    c.energy = std::max(c.energy, std::abs(sys.energy(r.q, r.v) - E0) / m.simulation.energy_scale);
  }
  c.difference /= size;
  return c;
}

// The 10-rod chain at dt 0.01 up to 0.45 s: the step at 0.39 s, where the
// chain whips, ran out of iterations at a rate of 0.5 without the exact
// Jacobian. Exact energy (docs/accuracy-cost.md: 1e-12 of the energy
// scale) and the augmented step's solution (the same equations).
TEST(NewtonLinearStop, TenRodChainAtItsLargestStep) {
  const ChainRun c = run_chain("S3_chain_N10.yaml", 0.01, 45);
  ASSERT_TRUE(c.completed) << c.reason;
  ReducedOptions never;
  never.exact_jacobian_rate = 0.0;
  const ChainRun without = run_chain("S3_chain_N10.yaml", 0.01, 45, never);
  EXPECT_FALSE(without.completed) << "the step at 0.39 s converges without the exact Jacobian";
  EXPECT_LE(c.energy, 1e-12);
  EXPECT_LE(c.difference, 1e-9);
  RecordProperty("iterations_reduced", std::to_string(c.iterations_reduced));
  RecordProperty("iterations_augmented", std::to_string(c.iterations_augmented));
}

// The 50-rod chain at dt 0.005 up to 0.8 s: the step at 0.75 s failed so.
TEST(NewtonLinearStop, FiftyRodChainAtItsLargestStep) {
  const ChainRun c = run_chain("S3_chain_N50.yaml", 0.005, 160);
  ASSERT_TRUE(c.completed) << c.reason;
  EXPECT_LE(c.energy, 1e-12);
  EXPECT_LE(c.difference, 1e-9);
  RecordProperty("iterations_reduced", std::to_string(c.iterations_reduced));
  RecordProperty("iterations_augmented", std::to_string(c.iterations_augmented));
}

}  // namespace
}  // namespace hamilton
