// The SUNDIALS baselines (docs/theory.md, baselines) on the paper's bowl: CVODE
// in minimal coordinates and as an index-1 ODE, IDA on the index-2 DAE, all
// at their default tolerances (rtol 1e-8, atol 1e-10), 5 s, output every 1 ms.
//
// Bounds are set from the tolerances, not from measured values: CVODE and
// IDA control the local error per internal step to about rtol |y| + atol, so
// over the few hundred to thousand steps of a 5 s run the global error of a
// position (|q| ~ 1 m) stays well inside 100 rtol = 1e-6 m, and the energy
// error inside 1e-5 relative.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <thread>

#include "bodies/particle.hpp"
#include "effects/gravity.hpp"
#include "hamilton/errors.hpp"
#include "hamilton/hamilton_scheme.hpp"
#include "hamilton/initial_conditions.hpp"
#include "hamilton/simulator.hpp"
#include "joints/point_on_surface.hpp"
#include "schemes/cvode_scheme.hpp"
#include "schemes/ida_scheme.hpp"

namespace hamilton {
namespace {

constexpr double kGravity = 9.806555;
constexpr double kDuration = 5.0;
constexpr double kOutputInterval = 1e-3;
// Global error allowance of a position at the default tolerances (see top).
constexpr double kTrajectoryTolerance = 1e-6;
constexpr double kEnergyTolerance = 1e-5;

// The paper's bowl z = a x^2 + b y^2 (m = 1, x0 = 1, v0 = 0.2; z0, w0 from
// the constraint), built here so that these tests depend on nothing else in tests/.
struct Bowl {
  System system;
  State initial;
};

std::unique_ptr<Bowl> make_bowl(double a, double b) {
  auto bowl = std::make_unique<Bowl>();
  auto& p = bowl->system.emplace_body<Particle>("particle", 1.0);
  bowl->system.add_constraint(std::make_unique<PointOnSurface>("bowl", p, Vector3::Zero(),
                                                               std::make_shared<Paraboloid>(a, b)));
  bowl->system.add_potential(
      std::make_unique<Gravity>("gravity", std::vector<const Body*>{&p}, Vector3(0, 0, -kGravity)));
  bowl->system.finalize();
  InitialState init;
  init.state.q = Vector3(1, 0, 0);
  init.state.v = Vector3(0, 0.2, 0);
  init.position_free = {false, false, true};
  init.velocity_free = {false, false, true};
  make_consistent(bowl->system, init, InconsistentPolicy::Refuse);
  bowl->initial = init.state;
  return bowl;
}

// Least-squares slope of dE(t): the energy drift per second.
class EnergyTrend final : public Observer {
 public:
  void on_step(const State& s, const Sample& sample, const MetricsAccumulator&) override {
    const double e = sample.energy_change;
    n_ += 1.0;
    st_ += s.t;
    se_ += e;
    stt_ += s.t * s.t;
    ste_ += s.t * e;
  }
  double per_second() const { return (n_ * ste_ - st_ * se_) / (n_ * stt_ - st_ * st_); }

 private:
  double n_ = 0.0, st_ = 0.0, se_ = 0.0, stt_ = 0.0, ste_ = 0.0;
};

RunSummary run(const Bowl& bowl, Scheme& scheme, double dt = kOutputInterval,
               Observer* observer = nullptr) {
  RunOptions o;
  o.dt = dt;
  o.duration = kDuration;
  return simulate(bowl.system, scheme, bowl.initial, o, observer);
}

std::string failure_of(const RunSummary& s) { return s.failure ? s.failure->reason : ""; }

void report(const Scheme& scheme, const RunSummary& s, double drift_per_second) {
  std::printf(
      "  %s\n  dE max %.2e rms %.2e drift %.2e/s; |g| max %.2e; |G v| max %.2e; "
      "%ld internal steps, %ld nonlinear iterations\n",
      scheme.description().c_str(), s.energy.max_abs, s.energy.rms(), drift_per_second,
      s.position.max_abs, s.velocity.max_abs, s.internal_steps, s.newton_iterations_total);
}

double max_position_difference(const State& a, const State& b) {
  return (a.q.head<2>() - b.q.head<2>()).cwiseAbs().maxCoeff();
}

// (a) The paper's ODE: constraint eliminated, so both constraints hold to
// round-off; the trajectory agrees with the end-point Hamilton's-law step.
TEST(CvodeMinimal, AdamsOnTheBowl) {
  auto bowl = make_bowl(0.5, 0.5);
  CvodeScheme cvode(bowl->system);
  EXPECT_EQ(cvode.name(), "cvode");
  EXPECT_EQ(cvode.method(), CvodeOptions::Method::Adams);
  ASSERT_EQ(cvode.form(), CvodeOptions::Form::Minimal);
  EXPECT_EQ(cvode.description(),
            "CVODE Adams (fixed point), minimal coordinates, rtol 1e-8, atol 1e-10");
  EnergyTrend trend;
  const RunSummary s = run(*bowl, cvode, kOutputInterval, &trend);
  report(cvode, s, trend.per_second());
  ASSERT_TRUE(s.completed) << failure_of(s);
  EXPECT_LT(s.position.max_abs, 1e-15);  // z = f(x, y) is rebuilt, not integrated
  EXPECT_LT(s.velocity.max_abs, 1e-15);
  EXPECT_LT(s.energy.max_abs, kEnergyTolerance);
  EXPECT_GT(s.newton_iterations_total, 0);
  EXPECT_GE(cvode.internal_steps(), 100);  // its own steps, not the 5000 outputs
  EXPECT_LT(cvode.internal_steps(), s.steps);

  // The end-point scheme is second order: halving its step from 2e-4 to 1e-4
  // changes the result by about 3/4 of its error at 2e-4, i.e. 3 times its
  // error at 1e-4, so that change bounds the reference's own error.
  const auto endpoint_at = [&](double dt) {
    HamiltonScheme endpoint(bowl->system, HamiltonOptions{});
    const RunSummary e = run(*bowl, endpoint, dt);
    EXPECT_TRUE(e.completed) << failure_of(e);
    return endpoint.state();
  };
  const State fine = endpoint_at(1e-4);
  const State coarse = endpoint_at(2e-4);
  const double reference_error = max_position_difference(coarse, fine);
  const double difference = max_position_difference(cvode.state(), fine);
  std::printf("  final x, y: |cvode - endpoint(1e-4)| = %.2e m, endpoint error bound %.2e m\n",
              difference, reference_error);
  EXPECT_LT(difference, reference_error + kTrajectoryTolerance);
}

// The minimal form reports the multiplier of the equivalent Cartesian system;
// the index-1 form computes it directly.
TEST(CvodeMinimal, MultiplierMatchesTheIndex1Form) {
  auto bowl = make_bowl(0.5, 0.5);
  CvodeScheme minimal(bowl->system);
  CvodeOptions o;
  o.form = CvodeOptions::Form::Index1;
  CvodeScheme index1(bowl->system, o);
  minimal.initialize(bowl->initial);
  index1.initialize(bowl->initial);
  ASSERT_EQ(minimal.state().lambda.size(), 1);
  EXPECT_NEAR(minimal.state().lambda[0], index1.state().lambda[0], 1e-12);
  for (int k = 0; k < 100; ++k) {
    ASSERT_TRUE(minimal.advance(0.01).ok());
    ASSERT_TRUE(index1.advance(0.01).ok());
  }
  EXPECT_NEAR(minimal.state().lambda[0], index1.state().lambda[0], 1e-5);
}

// (b) BDF with Newton and the dense solver: the same trajectory.
TEST(CvodeMinimal, BdfOnTheBowl) {
  auto bowl = make_bowl(0.5, 0.5);
  CvodeOptions o;
  o.method = CvodeOptions::Method::Bdf;
  CvodeScheme bdf(bowl->system, o);
  EXPECT_EQ(bdf.description(),
            "CVODE BDF (Newton, dense), minimal coordinates, rtol 1e-8, atol 1e-10");
  EnergyTrend trend;
  const RunSummary s = run(*bowl, bdf, kOutputInterval, &trend);
  report(bdf, s, trend.per_second());
  ASSERT_TRUE(s.completed) << failure_of(s);
  EXPECT_LT(s.position.max_abs, 1e-15);
  EXPECT_LT(s.energy.max_abs, kEnergyTolerance);
  EXPECT_GT(s.newton_iterations_total, 0);

  CvodeScheme adams(bowl->system);
  ASSERT_TRUE(run(*bowl, adams).completed);
  EXPECT_LT(max_position_difference(bdf.state(), adams.state()), 2 * kTrajectoryTolerance);
}

// (c) The index-1 ODE imposes only d2g/dt2 = 0: g and G v drift with the
// integration error, but stay small at the default tolerances.
TEST(CvodeIndex1, DriftsButStaysSmallOnTheBowl) {
  auto bowl = make_bowl(0.5, 0.5);
  for (auto method : {CvodeOptions::Method::Adams, CvodeOptions::Method::Bdf}) {
    CvodeOptions o;
    o.method = method;
    o.form = CvodeOptions::Form::Index1;
    CvodeScheme cvode(bowl->system, o);
    ASSERT_EQ(cvode.form(), CvodeOptions::Form::Index1);
    EnergyTrend trend;
    const RunSummary s = run(*bowl, cvode, kOutputInterval, &trend);
    report(cvode, s, trend.per_second());
    ASSERT_TRUE(s.completed) << failure_of(s);
    EXPECT_GT(s.position.max_abs, 1e-14);  // drift, unlike the minimal form
    EXPECT_LT(s.position.max_abs, 1e-4);
    EXPECT_LT(s.energy.max_abs, kEnergyTolerance);
    EXPECT_EQ(cvode.state().lambda.size(), 1);
  }
}

// (d) The paper's index-2 DAE: the velocity constraint is an equation of
// the step, so it holds to the solver's tolerance at every output (outputs
// are interpolated: about rtol |v| + atol, |v| up to 3.2 m/s, times a margin
// of 100). The position constraint is not imposed and drifts; its drift is
// at most T max |G v| plus the accumulated local error of q over the
// ~1e3 internal steps, both well under 1e-4.
TEST(Ida, Index2DaeOnTheBowl) {
  auto bowl = make_bowl(0.5, 0.5);
  IdaScheme ida(bowl->system);
  EXPECT_EQ(ida.name(), "ida");
  EXPECT_EQ(ida.description(),
            "IDA index-2 DAE (velocity constraint, integrated multipliers out of the error "
            "test), rtol 1e-8, atol 1e-10");
  EnergyTrend trend;
  const RunSummary s = run(*bowl, ida, kOutputInterval, &trend);
  report(ida, s, trend.per_second());
  ASSERT_TRUE(s.completed) << failure_of(s);
  EXPECT_LT(s.velocity.max_abs, 100 * (1e-8 * 3.2 + 1e-10));
  EXPECT_GT(s.position.max_abs, 1e-14);
  EXPECT_LT(s.position.max_abs, 1e-4);
  EXPECT_LT(s.energy.max_abs, kEnergyTolerance);
  EXPECT_GT(s.newton_iterations_total, 0);

  CvodeScheme cvode(bowl->system);
  ASSERT_TRUE(run(*bowl, cvode).completed);
  EXPECT_LT(max_position_difference(ida.state(), cvode.state()), 2 * kTrajectoryTolerance);
  EXPECT_NEAR(ida.state().lambda[0], cvode.state().lambda[0], 1e-4);
}

// The solver's internal steps do not depend on the output interval
// (CV_NORMAL / IDA_NORMAL step past tout and interpolate): errors are flat in dt.
TEST(Ida, ResultDoesNotDependOnTheOutputInterval) {
  auto bowl = make_bowl(0.5, 0.5);
  IdaScheme coarse(bowl->system), fine(bowl->system);
  const RunSummary c = run(*bowl, coarse, 1e-2);
  const RunSummary f = run(*bowl, fine, 1e-4);
  ASSERT_TRUE(c.completed && f.completed);
  EXPECT_EQ(coarse.internal_steps(), fine.internal_steps());
  EXPECT_LT(max_position_difference(coarse.state(), fine.state()), 1e-12);
}

// (e) The elliptic bowl a = 0.5, b = 0.3 through both solvers.
TEST(EllipticBowl, CvodeAndIdaAgree) {
  auto bowl = make_bowl(0.5, 0.3);
  CvodeScheme cvode(bowl->system);
  ASSERT_EQ(cvode.form(), CvodeOptions::Form::Minimal);
  EnergyTrend cvode_trend;
  const RunSummary c = run(*bowl, cvode, kOutputInterval, &cvode_trend);
  report(cvode, c, cvode_trend.per_second());
  ASSERT_TRUE(c.completed) << failure_of(c);
  EXPECT_LT(c.position.max_abs, 1e-15);
  EXPECT_LT(c.energy.max_abs, kEnergyTolerance);

  CvodeOptions o;
  o.form = CvodeOptions::Form::Index1;
  CvodeScheme index1(bowl->system, o);
  const RunSummary c1 = run(*bowl, index1);
  ASSERT_TRUE(c1.completed) << failure_of(c1);
  EXPECT_LT(c1.position.max_abs, 1e-4);
  EXPECT_LT(c1.energy.max_abs, kEnergyTolerance);

  IdaScheme ida(bowl->system);
  EnergyTrend ida_trend;
  const RunSummary i = run(*bowl, ida, kOutputInterval, &ida_trend);
  report(ida, i, ida_trend.per_second());
  ASSERT_TRUE(i.completed) << failure_of(i);
  EXPECT_LT(i.velocity.max_abs, 100 * (1e-8 * 3.2 + 1e-10));
  EXPECT_LT(i.position.max_abs, 1e-4);
  EXPECT_LT(i.energy.max_abs, kEnergyTolerance);

  EXPECT_LT(max_position_difference(cvode.state(), ida.state()), 2 * kTrajectoryTolerance);
  EXPECT_LT(max_position_difference(cvode.state(), index1.state()), 2 * kTrajectoryTolerance);
}

// (f) A solver failure is a StepReport, not an exception: 5 internal steps
// cannot cover 1 s.
TEST(Failures, TooMuchWorkIsReported) {
  auto bowl = make_bowl(0.5, 0.5);
  CvodeOptions co;
  co.max_steps = 5;
  for (auto form : {CvodeOptions::Form::Minimal, CvodeOptions::Form::Index1}) {
    co.form = form;
    CvodeScheme cvode(bowl->system, co);
    cvode.initialize(bowl->initial);
    const StepReport r = cvode.advance(1.0);
    EXPECT_EQ(r.status, StepStatus::SolverError);
    EXPECT_NE(r.reason.find("CV_TOO_MUCH_WORK"), std::string::npos) << r.reason;
    EXPECT_EQ(cvode.state().t, 0.0);  // the state stays at the last output
  }
  IdaOptions io;
  io.max_steps = 5;
  IdaScheme ida(bowl->system, io);
  ida.initialize(bowl->initial);
  const StepReport r = ida.advance(1.0);
  EXPECT_EQ(r.status, StepStatus::SolverError);
  EXPECT_NE(r.reason.find("IDA_TOO_MUCH_WORK"), std::string::npos) << r.reason;

  // Through the simulator: the run ends with the reason, nothing thrown.
  IdaScheme ida2(bowl->system, io);
  RunOptions ro;
  ro.dt = 1.0;
  ro.duration = 2.0;
  const RunSummary s = simulate(bowl->system, ida2, bowl->initial, ro);
  EXPECT_FALSE(s.completed);
  ASSERT_TRUE(s.failure.has_value());
  EXPECT_EQ(s.failure->status, StepStatus::SolverError);
  EXPECT_FALSE(s.failure->reason.empty());
}

TEST(Failures, InvalidInputIsAModelError) {
  auto bowl = make_bowl(0.5, 0.5);
  CvodeOptions bad;
  bad.rtol = 0.0;
  EXPECT_THROW(CvodeScheme(bowl->system, bad), ModelError);
  IdaOptions bad_ida;
  bad_ida.atol = -1.0;
  EXPECT_THROW(IdaScheme(bowl->system, bad_ida), ModelError);

  // A free particle has no surface to eliminate.
  System free_fall;
  auto& p = free_fall.emplace_body<Particle>("particle", 2.0);
  free_fall.add_potential(
      std::make_unique<Gravity>("gravity", std::vector<const Body*>{&p}, Vector3(0, 0, -kGravity)));
  free_fall.finalize();
  std::string why;
  EXPECT_FALSE(CvodeScheme::minimal_form_applies(free_fall, &why));
  EXPECT_FALSE(why.empty());
  CvodeOptions minimal;
  minimal.form = CvodeOptions::Form::Minimal;
  EXPECT_THROW(CvodeScheme(free_fall, minimal), ModelError);

  // The same joint twice: dependent rows, a singular [M G^T; G 0]. CVODE
  // and IDA leave the second out (as the endpoint scheme does).
  System doubled;
  auto& q = doubled.emplace_body<Particle>("particle", 1.0);
  auto surface = std::make_shared<Paraboloid>(0.5, 0.5);
  doubled.add_constraint(std::make_unique<PointOnSurface>("a", q, Vector3::Zero(), surface));
  doubled.add_constraint(std::make_unique<PointOnSurface>("b", q, Vector3::Zero(), surface));
  doubled.finalize();
  CvodeScheme cvode(doubled);
  EXPECT_EQ(cvode.form(), CvodeOptions::Form::Index1);
  EXPECT_NO_THROW(cvode.initialize(bowl->initial));
  EXPECT_NE(cvode.description().find("1 redundant rows dropped"), std::string::npos);
  EXPECT_TRUE(cvode.advance(1e-3).ok());
  for (const auto form : {IdaOptions::Form::Index2, IdaOptions::Form::Ggl}) {
    IdaOptions io;
    io.form = form;
    IdaScheme ida(doubled, io);
    EXPECT_NO_THROW(ida.initialize(bowl->initial));
    EXPECT_EQ(ida.dropped_rows(), 1u);
    EXPECT_NE(ida.description().find("1 redundant rows dropped"), std::string::npos);
    EXPECT_TRUE(ida.advance(1e-3).ok());
    EXPECT_EQ(ida.state().lambda[1], 0.0);  // the dropped row's multiplier
  }
}

// The index-1 form with no constraints: free fall, a parabola in time.
TEST(CvodeIndex1, FreeFallWithoutConstraints) {
  System system;
  auto& p = system.emplace_body<Particle>("particle", 2.0);
  system.add_potential(
      std::make_unique<Gravity>("gravity", std::vector<const Body*>{&p}, Vector3(0, 0, -kGravity)));
  system.finalize();
  CvodeScheme cvode(system);
  ASSERT_EQ(cvode.form(), CvodeOptions::Form::Index1);
  State s0;
  s0.q = Vector3(0, 0, 10);
  s0.v = Vector3(1, 0, 0);
  cvode.initialize(s0);
  for (int k = 0; k < 100; ++k) ASSERT_TRUE(cvode.advance(0.01).ok());
  const double t = cvode.state().t;
  EXPECT_NEAR(t, 1.0, 1e-12);
  EXPECT_NEAR(cvode.state().q[0], t, 1e-8);
  EXPECT_NEAR(cvode.state().q[2], 10.0 - 0.5 * kGravity * t * t, 1e-8);
  EXPECT_EQ(cvode.state().lambda.size(), 0);
}

// initialize() restarts the integrator (CVodeReInit / IDAReInit): a second
// run from the same state repeats the first exactly.
TEST(Restart, InitializeAgainRepeatsTheRun) {
  auto bowl = make_bowl(0.5, 0.5);
  CvodeOptions bdf;
  bdf.method = CvodeOptions::Method::Bdf;
  bdf.form = CvodeOptions::Form::Index1;
  std::vector<std::unique_ptr<Scheme>> schemes;
  schemes.push_back(std::make_unique<CvodeScheme>(bowl->system));
  schemes.push_back(std::make_unique<CvodeScheme>(bowl->system, bdf));
  schemes.push_back(std::make_unique<IdaScheme>(bowl->system));
  for (auto& scheme : schemes) {
    State first[2];
    long steps[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
      scheme->initialize(bowl->initial);
      for (int i = 0; i < 50; ++i) ASSERT_TRUE(scheme->advance(0.01).ok());
      first[k] = scheme->state();
      steps[k] = scheme->internal_steps();
    }
    EXPECT_EQ(first[0].q, first[1].q) << scheme->description();
    EXPECT_EQ(first[0].v, first[1].v) << scheme->description();
    EXPECT_EQ(steps[0], steps[1]) << scheme->description();
  }
}

// Each scheme owns its SUNDIALS context: runs in parallel threads match a
// run on its own exactly.
TEST(Threads, IndependentSchemesGiveIdenticalResults) {
  auto bowl = make_bowl(0.5, 0.3);
  const auto final_state = [&](bool use_ida) {
    std::unique_ptr<Scheme> scheme;
    if (use_ida)
      scheme = std::make_unique<IdaScheme>(bowl->system);
    else
      scheme = std::make_unique<CvodeScheme>(bowl->system);
    run(*bowl, *scheme, 1e-2);
    return scheme->state();
  };
  const State cvode_alone = final_state(false), ida_alone = final_state(true);
  State results[4];
  std::vector<std::thread> threads;
  for (int k = 0; k < 4; ++k)
    threads.emplace_back([&, k] { results[k] = final_state(k % 2 == 1); });
  for (auto& t : threads) t.join();
  for (int k = 0; k < 4; ++k) {
    const State& alone = k % 2 == 1 ? ida_alone : cvode_alone;
    EXPECT_EQ(results[k].q, alone.q) << k;
    EXPECT_EQ(results[k].v, alone.v) << k;
  }
}

}  // namespace
}  // namespace hamilton
