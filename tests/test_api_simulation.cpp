// The embedding API (hamilton/simulation.hpp): failures as values with the
// command line's text, exceptions for misuse, state access, input loads.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bodies/particle.hpp"
#include "bodies/rigid_body.hpp"
#include "hamilton/csv_writer.hpp"
#include "hamilton/input_load.hpp"
#include "hamilton/simulation.hpp"
#include "model/yaml_loader.hpp"
#include "support/model_texts.hpp"

namespace hamilton {
namespace {

// The paper's failing formulation: constraints at step midpoints diverge
// (docs/paper-reproduction.md, finding 4). The facade reports it as a value
// whose reason is the text simulate() (and so multibody-sim) gives.
TEST(Simulation, FailedRunIsAValueWithTheCliReason) {
  Model model = load_model(HAMILTON_MODELS_DIR "/bowl.yaml");
  SimulationOptions o = Simulation::options_of(model);
  o.scheme.name = "midpoint";
  o.energy_limit = 1.0;
  Simulation sim(std::move(model), o);
  const RunResult r = sim.run(5.0);
  ASSERT_FALSE(r.completed());
  EXPECT_EQ(r.last.status, StepStatus::Diverged);

  Model again = load_model(HAMILTON_MODELS_DIR "/bowl.yaml");
  SchemeSpec spec = o.scheme;
  auto scheme = make_scheme(again.system, spec);
  RunOptions ro;
  ro.dt = o.dt;
  ro.duration = 5.0;
  ro.energy_limit = 1.0;
  const RunSummary summary = simulate(again.system, *scheme, again.initial.state, ro);
  ASSERT_TRUE(summary.failure.has_value());
  EXPECT_EQ(r.last.reason, summary.failure->reason);
  EXPECT_EQ(r.steps + 1, summary.failure->step);
}

// Step reduction through the API is the command line's: the pendulum at
// dt = 0.5 s fails without it (tests/hard_cases, "large dt") and, with it,
// Simulation::step() takes the same sub-steps simulate() takes, bit for bit,
// and keeps energy and the constraint to round-off.
TEST(Simulation, StepReductionIsTheCommandLines) {
  const double dt = 0.5, T = 20.0;
  Model model = load_model(HAMILTON_MODELS_DIR "/S1_pendulum.yaml");
  SimulationOptions o = Simulation::options_of(model);
  o.dt = dt;
  {
    Simulation plain(load_model(HAMILTON_MODELS_DIR "/S1_pendulum.yaml"), o);
    EXPECT_FALSE(plain.run(T).completed());
  }
  o.step_reduction.enabled = true;
  Simulation sim(std::move(model), o);
  long reductions = 0;
  for (long k = 1; k <= std::lround(T / dt); ++k) {
    const StepResult r = sim.step();
    ASSERT_TRUE(r.ok()) << r.reason;
    reductions += r.step_reductions;
  }
  EXPECT_GT(reductions, 0);
  EXPECT_LT(std::abs(sim.energy_change()), 1e-10);
  EXPECT_LT(sim.position_residuals().cwiseAbs().maxCoeff(), 1e-12);

  Model again = load_model(HAMILTON_MODELS_DIR "/S1_pendulum.yaml");
  auto scheme = make_scheme(again.system, o.scheme);
  RunOptions ro;
  ro.dt = dt;
  ro.duration = T;
  ro.step_reduction = o.step_reduction;
  const RunSummary summary = simulate(again.system, *scheme, again.initial.state, ro);
  ASSERT_TRUE(summary.completed);
  EXPECT_EQ(reductions, summary.step_reductions);
  EXPECT_EQ(sim.time(), scheme->state().t);
  EXPECT_EQ(sim.state().q, scheme->state().q);
  EXPECT_EQ(sim.state().v, scheme->state().v);
}

TEST(Simulation, MisuseThrowsActionableErrors) {
  Simulation sim = Simulation::load(HAMILTON_MODELS_DIR "/S1_pendulum.yaml");
  // A zero or non-finite step; h < 0 is a backward step (test_composition.cpp).
  EXPECT_THROW(sim.step(0.0), ModelError);
  EXPECT_THROW(sim.step(std::nan("")), ModelError);
  EXPECT_THROW(sim.run(sim.time()), ModelError);
  EXPECT_THROW(sim.body_state("nobody"), ModelError);
  EXPECT_THROW(sim.joint_state("nojoint"), ModelError);
  State wrong;
  wrong.q = Vector::Zero(3);
  wrong.v = Vector::Zero(3);
  try {
    sim.set_state(wrong);
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("the system has 12"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Simulation::load(HAMILTON_MODELS_DIR "/missing.yaml"), ModelFileError);
}

// The CSV's first row reports the velocity constraint G v + g_t as every
// later row does: for a prescribed hinge angle, G v alone is -g_t = the
// drive's rate (pi rad/s here), not zero.
TEST(Simulation, CsvFirstRowVelocityConstraintIncludesTheDrive) {
  Model model = load_yaml_model_from_string(testing::kDrivenHinge, "motor.yaml");
  Simulation sim(std::move(model));
  const std::string csv = ::testing::TempDir() + "motor.csv";
  {
    CsvWriter writer(csv);
    ASSERT_TRUE(sim.run(0.01, &writer).completed());
  }
  std::ifstream in(csv);
  std::string header, first;
  std::getline(in, header);
  std::getline(in, first);
  std::vector<std::string> names, values;
  for (std::stringstream h(header); std::getline(h, names.emplace_back(), ',');) {
  }
  for (std::stringstream r(first); std::getline(r, values.emplace_back(), ',');) {
  }
  int checked = 0;
  for (std::size_t c = 0; c < names.size() && c < values.size(); ++c)
    if (names[c].rfind("gdot:", 0) == 0) {
      EXPECT_LT(std::abs(std::stod(values[c])), 1e-9) << names[c];
      ++checked;
    }
  EXPECT_GT(checked, 5);  // six director rows, five hinge rows, the drive
}

// S1: the rod starts horizontal at rest; after run(), body and joint states
// agree with each other, and set_state() with a body state restarts there.
TEST(Simulation, BodyAndJointStatesAndSetState) {
  Simulation sim = Simulation::load(HAMILTON_MODELS_DIR "/S1_pendulum.yaml");
  const std::string csv = ::testing::TempDir() + "s1.csv";
  {
    CsvWriter writer(csv);
    ASSERT_TRUE(sim.run(0.5, &writer).completed());
  }
  EXPECT_NEAR(sim.time(), 0.5, 1e-15);
  EXPECT_EQ(sim.steps(), 500);
  const BodyState b = sim.body_state("rod1");
  const JointState j = sim.joint_state("hinge1");
  ASSERT_EQ(j.names, std::vector<std::string>{"angle"});
  // The hinge axis is -y: turning by phi about it takes x to cos x + sin (-y x x)
  // = (cos, 0, sin).
  const double phi = j.position[0];
  EXPECT_NEAR((b.orientation.col(0) - Vector3(std::cos(phi), 0, std::sin(phi))).norm(), 0, 1e-9);
  EXPECT_NEAR(b.angular_velocity.y(), -j.rate[0], 1e-9);
  EXPECT_NEAR(std::abs(sim.energy_change()), 0.0, 1e-12);
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("t,", 0), 0u);

  // Back to horizontal, at rest: the rod falls again from there.
  State s = sim.state();
  BodyState start;
  sim.set_body_state(s, "rod1", start);
  s.t = 0.0;
  sim.set_state(s, InconsistentPolicy::Refuse);
  EXPECT_EQ(sim.steps(), 0);
  EXPECT_NEAR(sim.joint_state("hinge1").position[0], 0.0, 1e-15);
  EXPECT_NEAR(sim.energy(), sim.initial_energy(), 0.0);
  EXPECT_LT(sim.position_residuals().cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT(sim.velocity_residuals().cwiseAbs().maxCoeff(), 1e-15);
}

// A constant input force F on a free particle: x(T) = F T^2 / (2 m), which
// the step (force at the midpoint) reproduces to round-off.
TEST(Simulation, InputForceOnAParticle) {
  System s;
  auto& p = s.emplace_body<Particle>("p", 2.0);
  auto& load = static_cast<InputLoad&>(s.add_force(std::make_unique<InputLoad>("push", p)));
  s.finalize();
  InitialState init;
  init.state.q = Vector::Zero(3);
  init.state.v = Vector::Zero(3);
  Simulation sim(std::move(s), init);
  load.set(Vector3(1.0, -2.0, 0.5));
  ASSERT_TRUE(sim.run(1.0).completed());
  EXPECT_NEAR((sim.state().q - Vector3(1.0, -2.0, 0.5) / 4.0).norm(), 0.0, 1e-12);
  EXPECT_THROW(load.set(Vector3::Zero(), Vector3(0, 0, 1)), ModelError);  // no orientation
}

// A constant input torque about a principal axis of a free rigid body at
// rest, added after finalize() as for a loaded model: w(T) = tau T / J.
TEST(Simulation, InputTorqueOnAFinalizedRigidBody) {
  System s;
  auto& b = s.emplace_body<RigidBody>("b", 1.0, Vector3::Zero(),
                                      Vector3(0.2, 0.25, 0.3).asDiagonal().toDenseMatrix());
  s.finalize();
  auto& spin = static_cast<InputLoad&>(s.add_force(std::make_unique<InputLoad>("spin", b)));
  InitialState init;
  init.state.q = b.coordinates(Pose{});
  init.state.v = Vector::Zero(12);
  Simulation sim(std::move(s), init);
  spin.set(Vector3::Zero(), Vector3(0, 0, 0.6));
  ASSERT_TRUE(sim.run(0.5).completed());
  // To O(h^2): the director rates at the step end are off the rigid tangent
  // space by about (w h)^2 / 12 = 8e-8 here.
  EXPECT_NEAR(sim.body_state("b").angular_velocity.z(), 0.6 * 0.5 / 0.3, 1e-6);
  EXPECT_LT(sim.position_residuals().cwiseAbs().maxCoeff(), 1e-13);
}

}  // namespace
}  // namespace hamilton
