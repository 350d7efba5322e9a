// Simulation::set_joint_state / set_joint_states: the system moved to given
// joint coordinates and rates, checked against closed-form kinematics and
// energy conservation; misuse is a ModelError naming the joint.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "hamilton/simulation.hpp"

namespace hamilton {
namespace {

using ::testing::HasSubstr;

double max_abs(const Vector& x) { return x.size() ? x.cwiseAbs().maxCoeff() : 0.0; }

JointState at(double position, double rate) {
  JointState s;
  s.position = Vector::Constant(1, position);
  s.rate = Vector::Constant(1, rate);
  return s;
}

std::string error_of(Simulation& sim, const std::string& joint, const JointState& s) {
  try {
    sim.set_joint_state(joint, s);
  } catch (const ModelError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ModelError for joint " << joint;
  return "";
}

TEST(SimulationJointState, RoundTripAndEnergyAfterwards) {
  Simulation sim = Simulation::load(HAMILTON_MODELS_DIR "/S2_double_pendulum.yaml");
  ASSERT_TRUE(sim.run(0.1).completed());
  const double t = sim.time();
  const double a1 = 0.4, w1 = 1.2, a2 = -2.8, w2 = 0.5;
  const ConsistencyReport r =
      sim.set_joint_states({{"hinge1", at(a1, w1)}, {"hinge2", at(a2, w2)}});
  EXPECT_GT(r.position_moved, 0.1);
  EXPECT_EQ(sim.time(), t);
  EXPECT_EQ(sim.steps(), 0);
  EXPECT_NEAR(sim.joint_state("hinge1").position[0], a1, 1e-12);
  EXPECT_NEAR(sim.joint_state("hinge2").position[0], a2, 1e-12);
  EXPECT_NEAR(sim.joint_state("hinge1").rate[0], w1, 1e-12);
  EXPECT_NEAR(sim.joint_state("hinge2").rate[0], w2, 1e-12);
  EXPECT_LT(max_abs(sim.position_residuals()), 1e-13);
  EXPECT_LT(max_abs(sim.velocity_residuals()), 1e-13);
  // Rod 2 hangs from rod 1's tip L (cos a1, 0, sin a1) at angle a1 + a2.
  const BodyState rod2 = sim.body_state("rod2");
  EXPECT_NEAR((rod2.position - Vector3(std::cos(a1), 0, std::sin(a1))).norm(), 0.0, 1e-12);
  EXPECT_NEAR(
      (rod2.orientation * Vector3(1, 0, 0) - Vector3(std::cos(a1 + a2), 0, std::sin(a1 + a2)))
          .norm(),
      0.0, 1e-12);
  // What joint_state() reads, set_joint_state() takes back unchanged.
  const State before = sim.state();
  sim.set_joint_state("hinge1", sim.joint_state("hinge1"));
  EXPECT_LT(max_abs(sim.state().q - before.q), 1e-12);
  EXPECT_LT(max_abs(sim.state().v - before.v), 1e-12);

  for (int i = 0; i < 1000; ++i) ASSERT_TRUE(sim.step().ok());
  EXPECT_LT(std::abs(sim.energy_change()), 1e-12);
}

// Only the crank given: the four-bar's loop closes around it.
TEST(SimulationJointState, FourBarCrankOnly) {
  Simulation sim = Simulation::load(HAMILTON_MODELS_DIR "/S4_fourbar.yaml");
  JointState crank;
  crank.position = Vector::Constant(1, -2.0);  // rates: not held, projected
  sim.set_joint_state("A", crank);
  EXPECT_NEAR(sim.joint_state("A").position[0], -2.0, 1e-12);
  EXPECT_LT(max_abs(sim.position_residuals()), 1e-12);
  EXPECT_LT(max_abs(sim.velocity_residuals()), 1e-12);
  for (int i = 0; i < 1000; ++i) ASSERT_TRUE(sim.step().ok());
  EXPECT_LT(std::abs(sim.energy_change()), 1e-11);
}

TEST(SimulationJointState, MisuseNamesTheJointAndKeepsTheState) {
  Simulation sim = Simulation::load(HAMILTON_MODELS_DIR "/slider_crank.yaml");
  const Vector q0 = sim.state().q;
  EXPECT_THAT(error_of(sim, "slid", at(0.5, 0.0)), HasSubstr("no joint named 'slid'"));
  JointState two;
  two.position = Vector::Zero(2);
  EXPECT_THAT(error_of(sim, "slide", two),
              HasSubstr("joint 'slide' (prismatic) has 1 coordinate; got 2 positions"));
  EXPECT_THAT(error_of(sim, "slide", at(std::numeric_limits<double>::quiet_NaN(), 0.0)),
              HasSubstr("joint 'slide'"));
  // r + l = 0.8 m is as far as the slider gets.
  EXPECT_THAT(error_of(sim, "slide", at(1.0, 0.0)),
              HasSubstr("joint 'slide': displacement 1 m cannot be reached"));
  EXPECT_EQ(max_abs(sim.state().q - q0), 0.0);

  Simulation top = Simulation::load(HAMILTON_MODELS_DIR "/heavy_top.yaml");
  JointState s;
  s.position = Vector::Zero(top.joint_state("pivot").position.size());
  EXPECT_THAT(error_of(top, "pivot", s), HasSubstr("joint 'pivot' (spherical)"));
}

}  // namespace
}  // namespace hamilton
