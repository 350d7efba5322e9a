// The hard cases of docs/stability.md, one test each, at their CI length
// (HAMILTON_STABILITY_FULL=1: the full length; under the sanitizers
// a twentieth). Every expectation is independent of the code under test:
// conservation laws, an analytic step map, the same problem in other units.
// Numbers that are reported, not asserted, are printed as
// "[stability] ..." lines.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "bodies/rigid_body.hpp"
#include "hamilton/errors.hpp"
#include "hamilton/hamilton_scheme.hpp"
#include "hard_case_support.hpp"

namespace hamilton::hard {
namespace {

// A point of a body in the world, and its velocity.
Vector3 point(const System& sys, const State& s, const std::string& body, const Vector3& xi) {
  const Body* b = sys.find_body(body);
  return b->point_map(xi) * s.q.segment(b->offset(), b->coordinate_count());
}

// `text` with every `a` and every `b` exchanged.
std::string swapped(std::string text, const std::string& a, const std::string& b) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    if (text.compare(i, a.size(), a) == 0) {
      out += b;
      i += a.size();
    } else if (text.compare(i, b.size(), b) == 0) {
      out += a;
      i += b.size();
    } else {
      out += text[i++];
    }
  }
  return out;
}

// Every state an observer sees must be finite: no NaN written as if fine.
class FiniteCheck final : public Observer {
 public:
  void on_step(const State& s, const Sample& sample, const MetricsAccumulator&) override {
    all_finite = all_finite && s.q.allFinite() && s.v.allFinite() && std::isfinite(sample.energy);
  }
  bool all_finite = true;
};

// ------------------------------------------------------------ long horizon

TEST(HardCase, BowlLongHorizon) {
  const Model bowl = load_model(model_path("bowl.yaml"));
  // 10^5 steps in CI, 10^6 full; 20 s (ten orbits) under the sanitizers.
  const double T = run_length(100.0, 1000.0, 20.0);
  EnergyConstraintSeries series("bowl_endpoint", full_length() ? 100 : 10);
  const Outcome e = run(bowl, "endpoint", 1e-3, T, &series);
  ASSERT_TRUE(e.summary.completed) << failure_reason(e.summary);
  EXPECT_LT(e.summary.energy.max_abs, 1e-10);
  EXPECT_LT(e.summary.position.max_abs, 1e-12);
  report("bowl endpoint", "steps", double(e.summary.steps));
  report("bowl endpoint", "max_dE", e.summary.energy.max_abs);
  report("bowl endpoint", "max_g", e.summary.position.max_abs);

  // The implicit scheme's energy error is bounded and periodic: its worst
  // over the second half of the run is no larger than over the first.
  struct Halves final : Observer {
    double T;
    double first = 0.0, second = 0.0;
    void on_step(const State& s, const Sample& x, const MetricsAccumulator&) override {
      (s.t < T / 2 ? first : second) =
          std::max(s.t < T / 2 ? first : second, std::abs(x.energy_change));
    }
  } halves;
  halves.T = T;
  const Outcome i = run(bowl, "implicit", 1e-3, T, &halves);
  ASSERT_TRUE(i.summary.completed) << failure_reason(i.summary);
  EXPECT_LT(i.summary.energy.max_abs, 1e-4);
  EXPECT_LT(halves.second, 1.1 * halves.first);
  report("bowl implicit", "max_dE_first_half", halves.first);
  report("bowl implicit", "max_dE_second_half", halves.second);

  // CVODE drifts; its rate is reported (|dE| at the end over the time).
  const Outcome c = run(bowl, "cvode", 1e-3, T);
  ASSERT_TRUE(c.summary.completed) << failure_reason(c.summary);
  report("bowl cvode", "final_dE", c.summary.energy.final);
  report("bowl cvode", "drift_rate_per_s", std::abs(c.summary.energy.final) / T);
  report("bowl cvode", "max_g", c.summary.position.max_abs);
}

// ------------------------------------------------------------------- chaos

TEST(HardCase, ChaoticDoublePendulum) {
  const Model dp = load_model(model_path("S2_double_pendulum.yaml"));
  const double T = run_length(5.0, 100.0);  // 5000 steps in CI, 10^5 full
  struct Tip final : Observer {
    Vector3 tip = Vector3::Zero();
    const System* sys = nullptr;
    void on_step(const State& s, const Sample&, const MetricsAccumulator&) override {
      tip = point(*sys, s, "rod2", Vector3(1, 0, 0));
    }
  } a, b;
  a.sys = b.sys = &dp.system;
  EnergyConstraintSeries series("double_pendulum", 10);
  struct Both final : Observer {
    Observer *x, *y;
    void on_step(const State& s, const Sample& m, const MetricsAccumulator& acc) override {
      x->on_step(s, m, acc);
      y->on_step(s, m, acc);
    }
  } both;
  both.x = &a;
  both.y = &series;
  const Outcome r = run(dp, "endpoint", 1e-3, T, &both);
  ASSERT_TRUE(r.summary.completed) << failure_reason(r.summary);
  EXPECT_LT(r.summary.energy.max_abs, 1e-10);
  EXPECT_LT(r.summary.position.max_abs, 1e-12);
  const Outcome h = run(dp, "endpoint", 5e-4, T, &b);
  ASSERT_TRUE(h.summary.completed) << failure_reason(h.summary);
  report("double pendulum", "steps", double(r.summary.steps));
  report("double pendulum", "max_dE", r.summary.energy.max_abs);
  report("double pendulum", "max_g", r.summary.position.max_abs);
  report("double pendulum", "tip_divergence_dt_vs_dt/2_m", (a.tip - b.tip).norm());
}

// --------------------------------------------------------------- stiffness

// Three particles on stiff springs (k/m = 1e8) at dt = 0.01 s, 16 to 70
// times the periods. On the line the springs are linear and the endpoint
// scheme is the midpoint rule, which keeps the energy of every normal mode
// separately (the fast modes are not damped and do not feed the slow one;
// their phase per step is 2 atan(w h / 2) instead of w h).
TEST(HardCase, StiffSpringChain) {
  const Model m = load_model(model_path("hard_cases/stiff_spring_chain.yaml"));
  const double k = 1e6, mass = 0.01;
  Matrix K(3, 3);
  K << 2, -1, 0, -1, 2, -1, 0, -1, 1;
  K *= k / mass;
  const Eigen::SelfAdjointEigenSolver<Matrix> modes(K);
  const Vector rest = (Vector(3) << 1.0, 2.0, 3.0).finished();
  auto modal_energies = [&](const State& s) {
    Vector u(3), v(3);
    for (int i = 0; i < 3; ++i) {
      u[i] = s.q[3 * i] - rest[i];
      v[i] = s.v[3 * i];
    }
    const Vector a = modes.eigenvectors().transpose() * u;
    const Vector b = modes.eigenvectors().transpose() * v;
    return Vector(0.5 * mass *
                  (b.array().square() + modes.eigenvalues().array() * a.array().square()));
  };
  // The adaptive step (rtol 1e-8) resolves the 0.35 ms period, about 2.4e4
  // steps per simulated second: its CI run is 1 s.
  const bool adaptive = hard_case_step() == "adaptive";
  const double T = adaptive ? run_length(1.0, 100.0) : run_length(10.0, 100.0);
  const double w_max = std::sqrt(modes.eigenvalues().maxCoeff());
  report("stiff chain", "fastest_period_s", 2 * M_PI / w_max);
  report("stiff chain", "dt_over_fastest_period", 0.01 * w_max / (2 * M_PI));

  // Without step reduction the Taylor predictor (h v + h^2 a / 2, metres
  // away at this h) sends Newton astray: the run stops, with the reason.
  FiniteCheck finite;
  const Outcome plain = run(m, "endpoint", 0.01, T, &finite);
  EXPECT_TRUE(finite.all_finite);
  if (!plain.summary.completed) {
    EXPECT_FALSE(plain.summary.failure->component.empty()) << plain.summary.failure->reason;
    report("stiff chain", "plain_failed_at_step", double(plain.summary.failure->step));
  }

  struct Last final : Observer {
    State s;
    void on_step(const State& x, const Sample&, const MetricsAccumulator&) override { s = x; }
  } last;
  StepReduction on;
  on.enabled = true;
  const Outcome r = run(m, "endpoint", 0.01, T, &last, on);
  ASSERT_TRUE(r.summary.completed) << failure_reason(r.summary);
  // Each step conserves the energy to round-off, which accumulates as a
  // random walk: 1e-10 for the fixed step's 1000 steps, growing as the
  // square root of the steps taken (the adaptive step's 2.4e4 per second).
  const double steps = double(std::max(r.summary.steps, r.summary.internal_steps));
  EXPECT_LT(r.summary.energy.max_abs, 1e-10 * std::sqrt(std::max(1.0, steps / 1000.0)));
  const Vector E0 = modal_energies(m.initial.state);
  const Vector E1 = modal_energies(last.s);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(E1[i], E0[i], 1e-9 * E0.sum()) << "mode " << i;
  report("stiff chain", "max_dE", r.summary.energy.max_abs);
  report("stiff chain", "step_reductions", double(r.summary.step_reductions));
  report("stiff chain", "steps", steps);
  report("stiff chain", "fast_mode_energy_change_rel", std::abs(E1[2] - E0[2]) / E0.sum());
}

// ------------------------------------------------------------ conditioning

TEST(HardCase, MassRatio1e6) {
  const std::string text = read_text("hard_cases/mass_ratio_chain.yaml");
  const double T = run_length(2.0, 10.0);
  // Light middle rod, then the inverse: light outer rods on a heavy middle.
  for (const bool inverse : {false, true}) {
    std::string t = text;
    if (inverse) {  // swap the heavy and the light rods' mass and inertia lines
      const std::string heavy_J =
          "{ixx: 5.0e-07, iyy: 0.020833333333333332, izz: 0.020833333333333332}";
      const std::string light_J =
          "{ixx: 5.0e-13, iyy: 2.0833333333333333e-08, izz: 2.0833333333333333e-08}";
      t = swapped(t, "mass: 1.0\n", "mass: 1.0e-6\n");
      t = swapped(t, heavy_J, light_J);
      t = replaced(t, "energy_scale: 9.81", "energy_scale: 4.905");
    }
    const Model m = load_yaml_model_from_string(t, inverse ? "heavy middle" : "light middle");
    const Outcome r = run(m, "endpoint", 1e-3, T);
    const std::string name = inverse ? "mass ratio (heavy middle)" : "mass ratio (light middle)";
    ASSERT_TRUE(r.summary.completed) << name << ": " << failure_reason(r.summary);
    EXPECT_LT(r.summary.position.max_abs, 1e-10) << name;
    EXPECT_LT(r.summary.energy.max_abs, 1e-10) << name;
    EXPECT_LE(r.summary.newton_iterations_max, 8 * newton_solves_per_step()) << name;
    report(name, "max_g", r.summary.position.max_abs);
    report(name, "max_dE", r.summary.energy.max_abs);
    report(name, "newton_iterations_max", r.summary.newton_iterations_max);
  }
}

// ----------------------------------------------------- singular instant

// The parallelogram passes phi = 0, where all links are collinear and the
// loop-closure Jacobian has rank 1 in the plane. Steps end near, not on, the
// singular configuration; the run either goes through with the constraints
// held or stops naming the joint, never with garbage.
TEST(HardCase, FourBarThroughToggle) {
  const Model m = load_model(model_path("hard_cases/toggle_parallelogram.yaml"));
  struct Crossings final : Observer {
    const System* sys = nullptr;
    int crossings = 0;
    double last_z = 1.0;
    double worst_coupler_tilt = 0.0;  // the parallelogram branch keeps it level
    bool finite = true;
    void on_step(const State& s, const Sample&, const MetricsAccumulator&) override {
      finite = finite && s.q.allFinite() && s.v.allFinite();
      const Vector3 B = point(*sys, s, "crank", Vector3(0.5, 0, 0));
      if (B.x() > 0 && (B.z() > 0) != (last_z > 0)) ++crossings;
      last_z = B.z();
      const Vector3 C = point(*sys, s, "coupler", Vector3(1.0, 0, 0));
      worst_coupler_tilt = std::max(worst_coupler_tilt, std::abs(C.z() - B.z()));
    }
  } obs;
  obs.sys = &m.system;
  const Outcome r = run(m, "endpoint", 1e-3, run_length(5.0, 20.0, 1.0), &obs);
  EXPECT_TRUE(obs.finite);
  if (r.summary.completed) {
    EXPECT_GE(obs.crossings, 1) << "never reached the collinear configuration";
    EXPECT_LT(r.summary.position.max_abs, 1e-10);
    EXPECT_LT(r.summary.energy.max_abs, 1e-10);
  } else {
    // A stop must say where and in which joint.
    EXPECT_FALSE(r.summary.failure->component.empty()) << r.summary.failure->reason;
  }
  report("four-bar toggle", "completed", r.summary.completed);
  report("four-bar toggle", "dead_centre_crossings", obs.crossings);
  report("four-bar toggle", "max_g", r.summary.position.max_abs);
  report("four-bar toggle", "max_dE", r.summary.energy.max_abs);
  report("four-bar toggle", "max_coupler_tilt_m", obs.worst_coupler_tilt);
}

// ------------------------------------------------------- redundant rows

TEST(HardCase, PlanarLoopOfSpatialRevolutes) {
  // S4 with a spatial revolute closing the loop: 3 of its rows repeat what
  // the other hinges already impose (docs/theory.md, closed loops).
  const std::string text =
      replaced(read_text("S4_fourbar.yaml"), "type: in_plane_revolute", "type: revolute");
  const Model m = load_yaml_model_from_string(text, "S4 spatial");
  HamiltonScheme scheme(m.system, HamiltonOptions{});
  RunOptions o;
  o.dt = 1e-3;
  o.duration = run_length(2.0, 20.0);
  o.energy_scale = m.simulation.energy_scale;
  const RunSummary s = simulate(m.system, scheme, m.initial.state, o);
  const RedundancyReport& red = scheme.redundancy();
  ASSERT_TRUE(red.checked);
  ASSERT_EQ(red.dependent_rows.size(), 3u);
  for (const auto& o2 : red.dependent) EXPECT_EQ(o2.component, "C") << o2.equation;
  EXPECT_NE(scheme.description().find("3 redundant rows dropped"), std::string::npos);
  ASSERT_TRUE(s.completed) << failure_reason(s);
  // The dropped rows hold too: the metrics measure every row.
  EXPECT_LT(s.position.max_abs, 1e-12);
  EXPECT_LT(s.energy.max_abs, 1e-10);
  report("spatial loop", "redundant_rows", double(red.dependent_rows.size()));
  report("spatial loop", "max_g", s.position.max_abs);
  report("spatial loop", "max_dE", s.energy.max_abs);
}

// ---------------------------------------------------------- very large dt

TEST(HardCase, VeryLargeStep) {
  // S1 (period about 1.9 s at this amplitude) at dt = 0.5 s, a quarter period.
  const Model m = load_model(model_path("S1_pendulum.yaml"));
  const double T = full_length() ? 200.0 : 20.0;  // 40 steps: cheap everywhere
  FiniteCheck plain_finite;
  const Outcome plain = run(m, "endpoint", 0.5, T, &plain_finite);
  EXPECT_TRUE(plain_finite.all_finite);
  ASSERT_FALSE(plain.summary.completed) << "expected Newton to fail this far from the predictor";
  EXPECT_EQ(plain.summary.failure->status, StepStatus::NotConverged);
  EXPECT_EQ(plain.summary.failure->component, "rod1");
  report("large dt", "plain_failed_at_t", plain.summary.failure->time);

  StepReduction on;
  on.enabled = true;
  FiniteCheck finite;
  const Outcome r = run(m, "endpoint", 0.5, T, &finite, on);
  EXPECT_TRUE(finite.all_finite);
  ASSERT_TRUE(r.summary.completed) << failure_reason(r.summary);
  EXPECT_GT(r.summary.step_reductions, 0);
  EXPECT_EQ(r.summary.steps, std::lround(T / 0.5));  // output stays on the dt grid
  EXPECT_LT(r.summary.energy.max_abs, 1e-10);
  EXPECT_LT(r.summary.position.max_abs, 1e-12);
  report("large dt", "step_reductions", double(r.summary.step_reductions));
  report("large dt", "smallest_step", r.summary.smallest_step);
  report("large dt", "max_dE", r.summary.energy.max_abs);

  // Too few halvings allowed: a clear failure that says so.
  on.max_halvings = 1;
  const Outcome capped = run(m, "endpoint", 0.5, T, nullptr, on);
  ASSERT_FALSE(capped.summary.completed);
  EXPECT_NE(capped.summary.failure->reason.find("after 1 step halvings"), std::string::npos)
      << capped.summary.failure->reason;
}

// ---------------------------------------------------- near-singular mass

TEST(HardCase, NearZeroPrincipalInertia) {
  // S1 with the rod's axial moment (5e-7 kg m^2 at r = 1e-3 m) taken down
  // to 1e-10 kg m^2, 1.2e-9 of the transverse moment: the director mass
  // matrix then has entries J_axial / 2 next to 1/12. The loader refuses a
  // moment below 1e-10 of the trace as zero (a line of mass).
  const std::string base = read_text("S1_pendulum.yaml");
  const auto at = base.find("ixx: ");
  ASSERT_NE(at, std::string::npos);
  const auto end = base.find(',', at);
  for (const char* ixx : {"1.0e-8", "1.0e-10"}) {
    std::string t = base;
    t.replace(at, end - at, std::string("ixx: ") + ixx);
    const Model m = load_yaml_model_from_string(t, std::string("thin rod ") + ixx);
    FiniteCheck finite;
    const Outcome r = run(m, "endpoint", 1e-3, run_length(2.0, 20.0), &finite);
    EXPECT_TRUE(finite.all_finite) << ixx;
    ASSERT_TRUE(r.summary.completed) << ixx << ": " << failure_reason(r.summary);
    EXPECT_LT(r.summary.energy.max_abs, 1e-10) << ixx;
    EXPECT_LT(r.summary.position.max_abs, 1e-12) << ixx;
    report(std::string("thin rod ixx=") + ixx, "max_dE", r.summary.energy.max_abs);
    report(std::string("thin rod ixx=") + ixx, "newton_iterations_max",
           r.summary.newton_iterations_max);
  }
  // A zero moment (or one below the tolerance) is refused at load, naming the body.
  for (const char* ixx : {"1.0e-12", "0.0"}) {
    std::string zero = base;
    zero.replace(at, end - at, std::string("ixx: ") + ixx);
    try {
      load_yaml_model_from_string(zero, "zero inertia");
      ADD_FAILURE() << "a zero principal moment was accepted";
    } catch (const ModelError& e) {
      EXPECT_NE(std::string(e.what()).find("rod1"), std::string::npos) << e.what();
      std::printf("[stability] inertia ixx = %s refused: %s\n", ixx, e.what());
    }
  }
}

// ------------------------------------------------------------- sensitivity

TEST(HardCase, SleepingTopInvariants) {
  const Model m = load_model(model_path("hard_cases/sleeping_top.yaml"));
  const auto* top = dynamic_cast<const RigidBody*>(m.system.find_body("top"));
  ASSERT_NE(top, nullptr);
  const State& s0 = m.initial.state;
  const Vector3 L0 = top->angular_momentum(s0.q, s0.v);
  struct Inv final : Observer {
    const RigidBody* top;
    Vector3 L0;
    double worst_Lz = 0.0, worst_axial = 0.0, worst_tilt = 0.0;
    void on_step(const State& s, const Sample&, const MetricsAccumulator&) override {
      const Vector3 L = top->angular_momentum(s.q, s.v);
      const Matrix3 R = RigidBody::orientation(s.q);
      worst_Lz = std::max(worst_Lz, std::abs(L.z() - L0.z()) / L0.norm());
      // Axial spin C w3 of a symmetric top is a first integral too.
      const double w3 = RigidBody::angular_velocity(s.q, s.v).dot(R.col(2));
      worst_axial = std::max(worst_axial, std::abs(0.01 * w3 - 0.5) / 0.5);
      worst_tilt = std::max(worst_tilt, std::acos(std::min(1.0, R(2, 2))));
    }
  } inv;
  inv.top = top;
  inv.L0 = L0;
  const Outcome r = run(m, "endpoint", 1e-3, run_length(10.0, 100.0), &inv);
  ASSERT_TRUE(r.summary.completed) << failure_reason(r.summary);
  // Round-off accumulates over the steps: 1e-13 after 10^4, 6e-13 after 10^5.
  EXPECT_LT(r.summary.energy.max_abs, 1e-11);
  EXPECT_LT(inv.worst_Lz, 1e-11);
  EXPECT_LT(inv.worst_axial, 1e-6);
  EXPECT_LT(inv.worst_tilt, 1e-3);  // it sleeps: the 1e-4 tilt stays small
  report("sleeping top", "max_dE", r.summary.energy.max_abs);
  report("sleeping top", "max_dLz_rel", inv.worst_Lz);
  report("sleeping top", "max_d_axial_spin_rel", inv.worst_axial);
  report("sleeping top", "max_tilt_rad", inv.worst_tilt);
}

TEST(HardCase, THandleNearIntermediateAxis) {
  const Model m = load_model(model_path("t_handle.yaml"));
  const auto* h = dynamic_cast<const RigidBody*>(m.system.find_body("handle"));
  ASSERT_NE(h, nullptr);
  struct Inv final : Observer {
    const RigidBody* h;
    Vector3 L0;
    double worst = 0.0;
    double min_x_axis = 1.0;  // the crossbar's axis flips: its x component goes to -1
    void on_step(const State& s, const Sample&, const MetricsAccumulator&) override {
      worst = std::max(worst, (h->angular_momentum(s.q, s.v) - L0).norm() / L0.norm());
      min_x_axis = std::min(min_x_axis, RigidBody::orientation(s.q)(0, 0));
    }
  } inv;
  inv.h = h;
  inv.L0 = h->angular_momentum(m.initial.state.q, m.initial.state.v);
  const Outcome r = run(m, "endpoint", 1e-3, run_length(10.0, 100.0), &inv);
  ASSERT_TRUE(r.summary.completed) << failure_reason(r.summary);
  // Round-off accumulates over the steps: 1.2e-13 after 10^4, 1.0e-12 after 10^5.
  EXPECT_LT(r.summary.energy.max_abs, 1e-11);
  EXPECT_LT(inv.worst, 1e-11);
  if (!kSanitized) {
    EXPECT_LT(inv.min_x_axis, -0.9);  // it flipped
  }
  report("T-handle", "max_dE", r.summary.energy.max_abs);
  report("T-handle", "max_dL_rel", inv.worst);
}

// ------------------------------------------------------------------ units

// S2 in units scaled by length L and mass M (time by sqrt(L / g)): the
// dimensionless problem is the same, so relative energy and constraint
// errors and the dimensionless end state must agree.
TEST(HardCase, ScalesGiveTheSameRelativeAccuracy) {
  auto scaled_text = [](double L, double M) {
    char buf[4096];
    std::snprintf(buf, sizeof buf, R"(
bodies:
  - {name: rod1, type: rigid_body, mass: %.17g, centre_of_mass: [%.17g, 0, 0],
     inertia: {ixx: %.17g, iyy: %.17g, izz: %.17g}, position: [0, 0, 0], orientation: {rpy: [0, 0, 0]}}
  - {name: rod2, type: rigid_body, mass: %.17g, centre_of_mass: [%.17g, 0, 0],
     inertia: {ixx: %.17g, iyy: %.17g, izz: %.17g}, position: [%.17g, 0, 0], orientation: {rpy: [0, 0, 0]}}
joints:
  - {name: hinge1, type: revolute, bodies: [world, rod1], frame_A: {position: [0, 0, 0], axis: [0, -1, 0]}, frame_B: {position: [0, 0, 0], axis: [0, -1, 0]}}
  - {name: hinge2, type: revolute, bodies: [rod1, rod2], frame_A: {position: [%.17g, 0, 0], axis: [0, -1, 0]}, frame_B: {position: [0, 0, 0], axis: [0, -1, 0]}}
effects:
  - {type: gravity, acceleration: [0, 0, -9.81]}
simulation: {energy_scale: %.17g}
)",
                  M, L / 2, M * 1e-6 * L * L / 2, M * L * L / 12, M * L * L / 12, M, L / 2,
                  M * 1e-6 * L * L / 2, M * L * L / 12, M * L * L / 12, L, L, 2 * M * 9.81 * L);
    return std::string(buf);
  };
  // In units of sqrt(L / g) s, at every length: S2 is chaotic, so over
  // longer runs round-off differences between the units grow (5.8e-6 after
  // 20 units), while the relative energy and constraint errors stay as here.
  const double tau = kSanitized ? 0.1 : 2.0;
  struct End final : Observer {
    const System* sys;
    Vector3 tip;
    void on_step(const State& s, const Sample&, const MetricsAccumulator&) override {
      tip = point(*sys, s, "rod2", Vector3::Zero());
    }
  };
  std::optional<Vector3> reference_tip;
  double worst_tip = 0.0;
  for (const double L : {1e-3, 1.0, 1e3})
    for (const double M : {1e-6, 1.0, 1e6}) {
      const Model m = load_yaml_model_from_string(scaled_text(L, M), "scaled S2");
      const double time_unit = std::sqrt(L);  // sqrt(L / g) up to the constant sqrt(g)
      End end;
      end.sys = &m.system;
      const Outcome r = run(m, "endpoint", 1e-3 * time_unit, tau * time_unit, &end);
      char name[64];
      std::snprintf(name, sizeof name, "scales L=%g M=%g", L, M);
      ASSERT_TRUE(r.summary.completed) << name << ": " << failure_reason(r.summary);
      EXPECT_LT(r.summary.energy.max_abs, 1e-10) << name;
      EXPECT_LT(r.summary.position.max_abs / L, 1e-12) << name;  // relative to the length
      const Vector3 tip = end.tip / L;
      if (!reference_tip) reference_tip = tip;
      worst_tip = std::max(worst_tip, (tip - *reference_tip).norm());
      report(name, "max_dE", r.summary.energy.max_abs);
      report(name, "max_g_over_L", r.summary.position.max_abs / L);
      report(name, "newton_per_step",
             double(r.summary.newton_iterations_total) / double(r.summary.steps));
    }
  // The same dimensionless trajectory to near round-off (2 characteristic times).
  EXPECT_LT(worst_tip, 1e-9);
  report("scales", "max_dimensionless_tip_difference", worst_tip);
}

// ----------------------------------------------------- bad initial state

TEST(HardCase, BadInitialConditions) {
  const std::string s4 = read_text("S4_fourbar.yaml");
  // The rocker's pivot end moved off D by 1e-3 m, then by 1 m.
  const std::string pivot = "position: [1.0, 0.0, 0.0]                     # m: D";
  for (const double off : {1e-3, 1.0}) {
    char moved[128];
    std::snprintf(moved, sizeof moved, "position: [%.17g, 0.0, 0.0]", 1.0 + off);
    const std::string text = replaced(s4, pivot, moved);
    try {
      const Model m = load_yaml_model_from_string(text, "moved S4");
      // Projected: the report says how far, and the run then holds.
      EXPECT_GT(m.consistency.position_residual_before, 0.5 * off);
      EXPECT_GT(m.consistency.position_moved, 0.0);
      const Outcome r = run(m, "endpoint", 1e-3, run_length(1.0, 10.0));
      ASSERT_TRUE(r.summary.completed) << failure_reason(r.summary);
      EXPECT_LT(r.summary.position.max_abs, 1e-12);
      report("bad initial", "offset_" + std::to_string(off) + "_moved",
             m.consistency.position_moved);
    } catch (const ModelError& e) {
      // Refused: one line with the reason.
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
      std::printf("[stability] bad initial offset %g refused: %s\n", off, e.what());
    }
    // With initial_conditions: refuse it is an error naming the policy.
    const std::string strict =
        replaced(text, "simulation:\n", "simulation:\n  initial_conditions: refuse\n");
    try {
      load_yaml_model_from_string(strict, "moved S4, refuse");
      ADD_FAILURE() << "an inconsistent state was accepted under 'refuse'";
    } catch (const ModelError& e) {
      EXPECT_NE(std::string(e.what()).find("refuse"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace hamilton::hard
