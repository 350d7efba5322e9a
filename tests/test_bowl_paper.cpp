// The seed paper's findings on the particle in a parabolic bowl, as
// assertions (docs/paper-reproduction.md; docs/theory.md, why energy is exact), with the bowl built
// in code.

#include <gtest/gtest.h>

#include <cmath>

#include "bowl_system.hpp"
#include "hamilton/hamilton_scheme.hpp"
#include "hamilton/simulator.hpp"
#include "schemes/implicit_scheme.hpp"

namespace hamilton {
namespace {

using testing::make_bowl;

// E_s of the benchmark scene S5: m g z0 + m |v0|^2 / 2.
constexpr double kEnergyScale = 9.806555 * 0.5 + 0.5 * 0.04;

RunSummary run(const System& system, Scheme& scheme, const State& s0, double dt, double T,
               Observer* obs = nullptr) {
  RunOptions o;
  o.dt = dt;
  o.duration = T;
  o.energy_scale = kEnergyScale;
  return simulate(system, scheme, s0, o, obs);
}

TEST(BowlPaper, InitialStateFromTheConstraint) {
  auto bowl = make_bowl();
  EXPECT_DOUBLE_EQ(bowl.initial.q[2], 0.5);  // z0 = a (x0^2 + y0^2)
  EXPECT_DOUBLE_EQ(bowl.initial.v[2], 0.0);  // w0 = 2 a (x0 u0 + y0 v0)
  EXPECT_NEAR(bowl.system.energy(bowl.initial.q, bowl.initial.v), kEnergyScale, 1e-15);
}

// Finding 5: constraints at the step end keep energy and g1 to round-off.
TEST(BowlPaper, EndpointConservesEnergyAndConstraintAtEveryStudyStep) {
  auto bowl = make_bowl();
  for (double dt : {0.05, 0.02, 0.01, 0.005, 0.002, 0.001, 0.0005, 0.0002}) {
    HamiltonScheme scheme(bowl.system, HamiltonOptions{});
    const RunSummary s = run(bowl.system, scheme, bowl.initial, dt, 5.0);
    ASSERT_TRUE(s.completed) << dt;
    EXPECT_LT(s.energy.max_abs, 1e-12) << "dt " << dt;
    EXPECT_LT(s.position.max_abs, 1e-13) << "dt " << dt;
    EXPECT_LE(s.newton_iterations_max, 6) << "dt " << dt;
  }
}

// The energy of the state projected onto the velocity constraint is what
// changes, by O(h^2); the velocity constraint itself is violated by O(h^2).
TEST(BowlPaper, EndpointVelocityConstraintAndProjectedEnergyAreSecondOrder) {
  auto bowl = make_bowl();
  double prev_v = 0.0, prev_e = 0.0;
  for (double dt : {0.004, 0.002, 0.001}) {
    HamiltonScheme scheme(bowl.system, HamiltonOptions{});
    const RunSummary s = run(bowl.system, scheme, bowl.initial, dt, 5.0);
    if (prev_v > 0.0) {
      EXPECT_NEAR(prev_v / s.velocity.max_abs, 4.0, 0.6) << dt;
      // At least second order; on this smooth motion it is in fact fourth.
      EXPECT_GT(prev_e / s.energy_projected.max_abs, 3.5) << dt;
    }
    prev_v = s.velocity.max_abs;
    prev_e = s.energy_projected.max_abs;
  }
}

// Finding 4: constraint at the midpoint -> energy grows until it diverges.
TEST(BowlPaper, MidpointEnergyGrowsAndTheRunSaysWhen) {
  auto bowl = make_bowl();
  HamiltonOptions o;
  o.placement = ConstraintPlacement::MidPoint;
  HamiltonScheme scheme(bowl.system, o);
  RunOptions ro;
  ro.dt = 1e-3;
  ro.duration = 5.0;
  ro.energy_scale = kEnergyScale;
  ro.energy_limit = 1.0;
  const RunSummary s = simulate(bowl.system, scheme, bowl.initial, ro);
  ASSERT_TRUE(s.energy_growth_time.has_value());
  EXPECT_GT(*s.energy_growth_time, 0.5);
  EXPECT_LT(*s.energy_growth_time, 5.0);
  EXPECT_GT(s.energy.max_abs, 1e-3);
  // Either it diverged (and the summary says when), or it grew past 1e-3.
  if (!s.completed) {
    ASSERT_TRUE(s.failure.has_value());
    EXPECT_GT(s.failure->time, *s.energy_growth_time);
    EXPECT_FALSE(s.failure->reason.empty());
  }
}

// docs/theory.md, why energy is exact: with g(qm) = 0 the end-point violation alternates in
// sign from step to step (the parasitic (-1)^n mode).
class ConstraintRecorder final : public Observer {
 public:
  void on_step(const State&, const Sample&, const MetricsAccumulator& m) override {
    g.push_back(m.last_constraints()[0]);
  }
  std::vector<double> g;
};

TEST(BowlPaper, MidpointEndViolationAlternatesInSign) {
  auto bowl = make_bowl();
  HamiltonOptions o;
  o.placement = ConstraintPlacement::MidPoint;
  HamiltonScheme scheme(bowl.system, o);
  ConstraintRecorder rec;
  run(bowl.system, scheme, bowl.initial, 1e-3, 1.0, &rec);
  // g(q2) = -g(q1) + (q2-q1)^T H (q2-q1) / 4: the increments alternate.
  int alternations = 0, counted = 0;
  for (std::size_t i = 2; i < rec.g.size(); ++i) {
    const double d1 = rec.g[i] - rec.g[i - 1], d0 = rec.g[i - 1] - rec.g[i - 2];
    ++counted;
    if (d1 * d0 < 0.0) ++alternations;
  }
  ASSERT_GT(counted, 500);
  EXPECT_GT(double(alternations) / counted, 0.95);
}

// Finding 3: the implicit (minimal-coordinate) solution has a second-order,
// periodic energy error and keeps the constraint exactly.
TEST(BowlPaper, ImplicitEnergyErrorIsSecondOrderAndPeriodic) {
  auto bowl = make_bowl();
  std::vector<double> max_de;
  for (double dt : {0.004, 0.002, 0.001}) {
    ImplicitScheme scheme(bowl.system, NewtonOptions{});
    const RunSummary s = run(bowl.system, scheme, bowl.initial, dt, 5.0);
    ASSERT_TRUE(s.completed);
    EXPECT_LT(s.position.max_abs, 1e-15);
    max_de.push_back(s.energy.max_abs);
  }
  EXPECT_NEAR(max_de[0] / max_de[1], 4.0, 0.3);
  EXPECT_NEAR(max_de[1] / max_de[2], 4.0, 0.3);
  // Periodic, not drifting: over 20 s the maximum is that of the first 5 s.
  ImplicitScheme scheme(bowl.system, NewtonOptions{});
  const RunSummary longer = run(bowl.system, scheme, bowl.initial, 0.002, 20.0);
  EXPECT_LT(longer.energy.max_abs, 1.1 * max_de[1]);
}

// Per step, E2 - E1 equals the discrete work of the non-conservative force
// (here viscous drag: dq . Q(vm) = -c |dq|^2 / h), to round-off.
class EnergyBalance final : public Observer {
 public:
  EnergyBalance(const System& s, double drag, double step) : sys(s), c(drag), h(step) {}
  void on_start(const System&, const State& s0) override { last = s0; }
  void on_step(const State& s, const Sample&, const MetricsAccumulator&) override {
    const Vector dq = s.q - last.q;
    const double work = -c * dq.squaredNorm() / h;
    const double dE = sys.energy(s.q, s.v) - sys.energy(last.q, last.v);
    worst = std::max(worst, std::abs(dE - work) / kEnergyScale);
    min_work = std::min(min_work, work);
    last = s;
  }
  const System& sys;
  double c, h;
  State last;
  double worst = 0.0;
  double min_work = 0.0;
};

TEST(BowlPaper, EndpointEnergyBalancePerStepWithDrag) {
  const double c = 0.3, h = 0.002;
  auto bowl = make_bowl(0.5, 0.5, c);
  HamiltonScheme scheme(bowl.system, HamiltonOptions{});
  EnergyBalance balance(bowl.system, c, h);
  RunOptions o;
  o.dt = h;
  o.duration = 2.0;
  o.energy_scale = kEnergyScale;
  const RunSummary s = simulate(bowl.system, scheme, bowl.initial, o, &balance);
  ASSERT_TRUE(s.completed);
  EXPECT_LT(balance.worst, 1e-14);
  EXPECT_LT(balance.min_work, 0.0);  // the drag did remove energy
}

// The trajectory converges with order 2 against a much finer run.
TEST(BowlPaper, EndpointTrajectoryIsSecondOrder) {
  auto bowl = make_bowl(0.5, 0.3);
  auto final_q = [&](double dt) {
    HamiltonScheme scheme(bowl.system, HamiltonOptions{});
    run(bowl.system, scheme, bowl.initial, dt, 1.0);
    return Vector(scheme.state().q);
  };
  const Vector ref = final_q(1e-5);
  const double e1 = (final_q(0.004) - ref).norm();
  const double e2 = (final_q(0.002) - ref).norm();
  const double e3 = (final_q(0.001) - ref).norm();
  EXPECT_NEAR(std::log2(e1 / e2), 2.0, 0.1);
  EXPECT_NEAR(std::log2(e2 / e3), 2.0, 0.1);
}

// The sparse (KLU) and dense (partial pivoting LU) paths solve the same
// equations: the same trajectory to round-off.
TEST(BowlPaper, SparseAndDensePathsAgree) {
  auto bowl = make_bowl(0.5, 0.3);
  HamiltonOptions sparse;
  sparse.newton.linear_solver = LinearSolver::Klu;
  HamiltonScheme a(bowl.system, HamiltonOptions{});
  HamiltonScheme b(bowl.system, sparse);
  const RunSummary sa = run(bowl.system, a, bowl.initial, 1e-3, 2.0);
  const RunSummary sb = run(bowl.system, b, bowl.initial, 1e-3, 2.0);
  ASSERT_TRUE(sa.completed && sb.completed);
  EXPECT_EQ(b.storage(), Storage::Sparse);
  EXPECT_LT((a.state().q - b.state().q).norm(), 1e-12);
  EXPECT_LT(sb.energy.max_abs, 1e-12);
}

// The elliptic bowl (a != b), which the paper mentions, through the direct schemes.
TEST(BowlPaper, EllipticBowlDirectSchemes) {
  auto bowl = make_bowl(0.5, 0.3);
  HamiltonScheme end(bowl.system, HamiltonOptions{});
  const RunSummary se = run(bowl.system, end, bowl.initial, 1e-3, 5.0);
  EXPECT_TRUE(se.completed);
  EXPECT_LT(se.energy.max_abs, 1e-12);
  EXPECT_LT(se.position.max_abs, 1e-13);
  ImplicitScheme imp(bowl.system, NewtonOptions{});
  const RunSummary si = run(bowl.system, imp, bowl.initial, 1e-3, 5.0);
  EXPECT_TRUE(si.completed);
  EXPECT_LT(si.energy.max_abs, 1e-5);
  // Both schemes approximate the same motion (2nd order, dt = 1e-3).
  EXPECT_LT((end.state().q - imp.state().q).norm(), 1e-3);
}

}  // namespace
}  // namespace hamilton
