// The energy account (docs/theory.md, energy accounts): over every step the
// discrete energy changes by exactly the work the non-conservative elements
// do as the step applies them, so E - E0 + dissipated - supplied stays at
// round-off on damped, driven, loaded and impacting models, for every
// formulation of the endpoint step. The work itself is checked against
// independent expectations: a constant force's work is F . (x - x0), a
// driven rod's supplied work is its closed-form energy change, an impact
// loses (1 - e^2)/2 m v^2, and a linear damped oscillator dissipates what
// its closed-form energy decay says, to the scheme's order.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>

#include "effects/joint_damper.hpp"
#include "hamilton/contact_scheme.hpp"
#include "hamilton/simulator.hpp"
#include "model/load_model.hpp"
#include "model/yaml_loader.hpp"
#include "schemes/scheme_factory.hpp"

namespace hamilton {
namespace {

std::string model_path(const std::string& name) {
  return std::string(HAMILTON_MODELS_DIR) + "/" + name;
}

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Per step: the balance in J, and whether the dissipated work ever fell.
struct AccountTrack final : Observer {
  const System* system = nullptr;
  double E0 = 0.0, worst_balance = 0.0, largest_dissipation_drop = 0.0, last_dissipated = 0.0;
  Sample last;
  void on_start(const System& s, const State& x) override {
    system = &s;
    E0 = s.energy(x.q, x.v);
  }
  void on_step(const State& x, const Sample& sample, const MetricsAccumulator&) override {
    const double b = system->energy(x.q, x.v) - E0 + sample.dissipated - sample.supplied;
    worst_balance = std::max(worst_balance, std::abs(b));
    largest_dissipation_drop =
        std::max(largest_dissipation_drop, last_dissipated - sample.dissipated);
    last_dissipated = sample.dissipated;
    last = sample;
  }
};

struct AccountRun {
  RunSummary summary;
  AccountTrack track;
  State end;
};

AccountRun run(const Model& model, SchemeSpec spec, double dt, double duration) {
  auto scheme = make_scheme(model.system, spec);
  RunOptions o;
  o.dt = dt;
  o.duration = duration;
  o.energy_scale = model.simulation.energy_scale;
  AccountRun r;
  r.summary = simulate(model.system, *scheme, model.initial.state, o, &r.track);
  r.end = scheme->state();
  return r;
}

// The balance closes to round-off of the energies involved: a few hundred
// eps of the largest of E0 and the work, per sqrt of the steps.
void expect_balanced(const AccountRun& r, double joules, const std::string& what) {
  SCOPED_TRACE(what);
  std::printf(
      "%s: max |E - E0 + dissipated - supplied| %.2e J, dissipated %.6g J, supplied %.6g J\n",
      what.c_str(), r.track.worst_balance, r.summary.work.dissipated, r.summary.work.supplied);
  ASSERT_TRUE(r.summary.completed) << (r.summary.failure ? r.summary.failure->reason : "");
  EXPECT_TRUE(r.summary.energy_account_exact);
  EXPECT_LT(r.track.worst_balance, joules);
  EXPECT_LT(r.summary.balance.max_abs * r.summary.energy_scale, joules);
  EXPECT_FALSE(r.summary.energy_growth_time.has_value());  // judged on the balance
}

TEST(EnergyAccount, DampedChainEveryFormulation) {
  const Model model = load_model(model_path("spring_mass_damper_chain.yaml"));
  for (const auto& [label, spec] : std::vector<std::pair<std::string, SchemeSpec>>{{"endpoint", {}},
                                                                                   {"order 4",
                                                                                    [] {
                                                                                      SchemeSpec s;
                                                                                      s.order = 4;
                                                                                      return s;
                                                                                    }()},
                                                                                   {"adaptive", [] {
                                                                                      SchemeSpec s;
                                                                                      s.adaptive =
                                                                                          true;
                                                                                      s.rtol = 1e-7;
                                                                                      return s;
                                                                                    }()}}) {
    const AccountRun r = run(model, spec, 0.01, 2.0);
    expect_balanced(r, 1e-12, label);
    // The dampers take a real share of the 24.5 J scale, and never give any back.
    EXPECT_GT(r.summary.work.dissipated, 0.05) << label;
    EXPECT_LT(r.track.largest_dissipation_drop, 1e-15) << label;
    EXPECT_EQ(r.summary.work.supplied, 0.0) << label;
    // Without the account the old alarm would have fired: |dE| > 1e-3.
    EXPECT_GT(r.summary.energy.max_abs, 1e-3) << label;
  }
}

TEST(EnergyAccount, PandaWithDampers) {
  const Model model = load_model(model_path("panda_dampers.yaml"));
  const AccountRun r = run(model, {}, 1e-3, 0.3);
  expect_balanced(r, 1e-12, "panda_dampers");
  EXPECT_GT(r.summary.work.dissipated, 1e-6);
  EXPECT_LT(r.track.largest_dissipation_drop, 1e-16);
}

TEST(EnergyAccount, ReducedStepWithJointDampers) {
  Model model = load_model(model_path("S2_double_pendulum.yaml"));
  for (const auto& joint : {"hinge1", "hinge2"}) {
    const Constraint* c = model.system.find_constraint(joint);
    ASSERT_NE(c, nullptr) << joint;
    model.system.add_force(std::make_unique<JointDamper>(std::string(joint) + ".damper", *c, 0.05));
  }
  for (const std::string f : {"augmented", "reduced"}) {
    SchemeSpec spec;
    spec.formulation = f;
    const AccountRun r = run(model, spec, 1e-3, 1.0);
    expect_balanced(r, 1e-12, f);
    EXPECT_GT(r.summary.work.dissipated, 0.01) << f;
  }
}

// A 1 m, 1 kg rod hinged at the origin about -y, its angle driven through
// f(t) = 0.4 + 0.6 sin(2 pi 0.7 t) under gravity: its energy is known in
// closed form along the drive, E(t) = I_O f'^2 / 2 + m g (L/2) sin f, so
// the supplied work must be E(t) - E(0) (to the scheme's O(h^2)).
TEST(EnergyAccount, PrescribedMotionSuppliesTheClosedFormEnergy) {
  const std::string text = R"(
bodies:
  - {name: rod, type: rigid_body, mass: 1.0, centre_of_mass: [0.5, 0, 0],
     inertia: {ixx: 5e-7, iyy: 0.0833333333333333, izz: 0.0833333333333333},
     position: [0, 0, 0], orientation: {rpy: [0, -0.4, 0]}}
joints:
  - {name: hinge, type: revolute, bodies: [world, rod], frame_A: {axis: [0, -1, 0]},
     frame_B: {axis: [0, -1, 0]}}
  - name: motor
    type: prescribed_motion
    joint: hinge
    position: {function: sine, amplitude: 0.6, frequency: 0.7, offset: 0.4}
effects:
  - {type: gravity, acceleration: [0, 0, -9.81]}
simulation: {energy_scale: 4.905}
)";
  const Model model = load_yaml_model_from_string(text, "driven_rod");
  const double w = 2.0 * std::numbers::pi * 0.7, I_O = 0.0833333333333333 + 0.25;
  auto closed_form = [&](double t) {
    const double f = 0.4 + 0.6 * std::sin(w * t), df = 0.6 * w * std::cos(w * t);
    return 0.5 * I_O * df * df + 9.81 * 0.5 * std::sin(f);
  };
  const AccountRun r = run(model, {}, 1e-3, 2.0);
  expect_balanced(r, 1e-12, "driven rod");
  const double expected = closed_form(2.0) - closed_form(0.0);
  EXPECT_GT(std::abs(expected), 0.5);  // the motor does real work
  std::printf("supplied %.9f J, closed form %.9f J\n", r.summary.work.supplied, expected);
  EXPECT_NEAR(r.summary.work.supplied, expected, 2e-5);  // O(h^2): 7e-6 J measured
  EXPECT_EQ(r.summary.work.dissipated, 0.0);
}

// A constant force on the bowl's particle: the discrete work telescopes,
// sum F . (x2 - x1) = F . (x(T) - x(0)), whatever the path.
TEST(EnergyAccount, ConstantForceWorkIsForceTimesDisplacement) {
  std::string model_text = file_text(model_path("bowl.yaml"));
  const std::string gravity = "  - type: gravity\n";
  const auto at = model_text.find(gravity);
  ASSERT_NE(at, std::string::npos);
  model_text.insert(at, "  - {name: push, type: force, body: particle, value: [0.3, -0.2, 0.1]}\n");
  const Model model = load_yaml_model_from_string(model_text, "pushed_bowl");
  const AccountRun r = run(model, {}, 1e-3, 3.0);
  expect_balanced(r, 1e-12, "pushed bowl");
  const Vector3 F(0.3, -0.2, 0.1);
  const Vector3 dx = r.end.q.head<3>() - model.initial.state.q.head<3>();
  std::printf("supplied %.17g J, F . dx %.17g J\n", r.summary.work.supplied, F.dot(dx));
  EXPECT_NEAR(r.summary.work.supplied, F.dot(dx), 1e-14);
  EXPECT_GT(std::abs(F.dot(dx)), 0.05);
}

// Each impact of the e = 0.8 ball on the ground loses (1 - e^2)/2 m v^2 of
// its approach speed v (e = 0 for the plastic one that begins its rest):
// the account's dissipated work is their sum, and the balance closes.
TEST(EnergyAccount, InelasticBallLosesWhatRestitutionSays) {
  const Model model = load_model(model_path("bouncing_ball_inelastic.yaml"));
  auto scheme = make_scheme(model.system, {});
  RunOptions o;
  o.dt = 1e-3;
  o.duration = 2.0;
  o.energy_scale = model.simulation.energy_scale;
  AccountTrack track;
  const RunSummary s = simulate(model.system, *scheme, model.initial.state, o, &track);
  ASSERT_TRUE(s.completed);
  const ContactTally& tally = *scheme->contacts();
  ASSERT_GT(tally.impacts, 20);
  ASSERT_EQ(tally.rests, 1);  // at rest by 1.82 s
  double restitution_law = 0.0;
  for (const ImpactEvent& ev : tally.events) {
    const double loss = 0.5 * (1.0 - ev.restitution * ev.restitution) * 0.5 * ev.approach_speed *
                        ev.approach_speed;  // (1 - e^2)/2 m v^2, m = 0.5 kg
    EXPECT_NEAR(ev.kinetic_before - ev.kinetic_after, loss, 1e-14) << "impact at t = " << ev.time;
    restitution_law += loss;
  }
  std::printf("%ld impacts: dissipated %.15f J, restitution law %.15f J, balance %.2e J\n",
              tally.impacts, s.work.dissipated, restitution_law, track.worst_balance);
  EXPECT_NEAR(s.work.dissipated, restitution_law, 1e-12);
  // The ball ends at rest on the ground: it lost all of m g h = 0.981 J.
  EXPECT_NEAR(s.work.dissipated, 0.5 * 9.81 * 0.2, 1e-6);
  EXPECT_LT(track.worst_balance, 1e-12);
  EXPECT_LT(s.balance.max_abs * s.energy_scale, 1e-12);
  EXPECT_FALSE(s.energy_growth_time.has_value());
}

// m x'' + c x' + k x = 0 along x (a particle on a spring and a damper from a
// world point, no gravity): E(t) = m x'^2/2 + k x^2/2 of the closed form
// x = e^(-z w t) (A cos wd t + B sin wd t). The dissipated work must be
// E(0) - E(T) to the scheme's order: 2 for the plain step, 4 composed.
TEST(EnergyAccount, DampedOscillatorDissipatesTheClosedFormDecay) {
  const double m = 2.0, k = 50.0, c = 1.5, L = 1.0, x0 = 0.1, u0 = -0.3, T = 2.0;
  std::ostringstream text;
  text.precision(17);
  text << "bodies:\n  - {name: p, type: particle, mass: " << m << ", position: [" << L + x0
       << ", 0, 0], velocity: [" << u0 << ", 0, 0]}\n"
       << "effects:\n  - {name: s, type: spring, bodies: [world, p], stiffness: " << k
       << ", rest_length: " << L << ", damping: " << c << "}\n"
       << "simulation: {energy_scale: 1.0}\n";
  const Model model = load_yaml_model_from_string(text.str(), "damped_oscillator");
  const double w = std::sqrt(k / m), z = c / (2.0 * std::sqrt(k * m)),
               wd = w * std::sqrt(1 - z * z);
  const double B = (u0 + z * w * x0) / wd;
  const double e = std::exp(-z * w * T);
  const double x = e * (x0 * std::cos(wd * T) + B * std::sin(wd * T));
  const double u = -z * w * x + e * wd * (-x0 * std::sin(wd * T) + B * std::cos(wd * T));
  const double E0 = 0.5 * m * u0 * u0 + 0.5 * k * x0 * x0;
  const double dissipated = E0 - (0.5 * m * u * u + 0.5 * k * x * x);
  for (const int order : {2, 4}) {
    SchemeSpec spec;
    spec.order = order;
    double err[2];
    for (int i = 0; i < 2; ++i) {
      const AccountRun r = run(model, spec, 0.02 / (1 << i), T);
      expect_balanced(r, 1e-13, "order " + std::to_string(order));
      err[i] = std::abs(r.summary.work.dissipated - dissipated);
    }
    const double rate = std::log2(err[0] / err[1]);
    std::printf("order %d: dissipated error %.3e / %.3e, rate %.3f\n", order, err[0], err[1], rate);
    EXPECT_NEAR(rate, order, 0.15) << "order " << order << ": " << err[0] << " / " << err[1];
  }
}

// The baselines keep no account: the metrics estimate the work from the
// output states (second order in their interval), enough for the alarm.
TEST(EnergyAccount, BaselineWorkIsEstimated) {
  const Model model = load_model(model_path("spring_mass_damper_chain.yaml"));
  SchemeSpec spec;
  spec.name = "cvode";
  spec.rtol = 1e-10;
  spec.atol = 1e-12;
  const AccountRun r = run(model, spec, 1e-3, 1.0);
  ASSERT_TRUE(r.summary.completed);
  EXPECT_FALSE(r.summary.energy_account_exact);
  EXPECT_GT(r.summary.work.dissipated, 0.05);
  EXPECT_GT(r.summary.energy.max_abs, 1e-3);
  std::printf("cvode: dissipated %.6g J, relative balance %.2e (estimated)\n",
              r.summary.work.dissipated, r.summary.balance.max_abs);
  EXPECT_LT(r.summary.balance.max_abs, 1e-5);
  EXPECT_FALSE(r.summary.energy_growth_time.has_value());
}

}  // namespace
}  // namespace hamilton
