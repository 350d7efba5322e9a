// Consistent initial conditions given by joint coordinates and rates
// (effects/joint_targets.hpp): the position and velocity projections hold
// the targets as extra prescribed-motion rows. Checked against the
// mechanisms' closed-form kinematics, not against the projection itself.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "effects/joint_targets.hpp"
#include "hamilton/errors.hpp"
#include "hamilton/simulation.hpp"
#include "joints/joint_coordinates.hpp"

namespace hamilton {
namespace {

double max_abs(const Vector& x) { return x.size() ? x.cwiseAbs().maxCoeff() : 0.0; }

// Holds the first coordinate of each named joint at (position, rate).
struct Target {
  std::string joint;
  std::optional<double> position, rate;
};
std::vector<HeldRow> held(const System& system, const std::vector<Target>& targets) {
  std::vector<HeldRow> out;
  for (const Target& t : targets)
    out.push_back(held_joint_target({system.find_constraint(t.joint), 0, t.position, t.rate}, 0.0));
  return out;
}

double energy_drift_after_1000_steps(Model model) {
  Simulation sim(std::move(model));
  for (int i = 0; i < 1000; ++i) EXPECT_TRUE(sim.step().ok());
  return std::abs(sim.energy() - sim.initial_energy());
}

// S2 released straight; given instead by its hinge angles and rates. Rod 1
// at phi1 = a1, rod 2 at phi1 + a2 (the hinge axes are -y, docs/theory.md, scenes).
TEST(JointTargets, DoublePendulumByJointAnglesAndRates) {
  Model model = load_model(HAMILTON_MODELS_DIR "/S2_double_pendulum.yaml");
  const double a1 = -1.1, a2 = 0.7, w1 = 1.5, w2 = -2.0;
  const auto rows = held(model.system, {{"hinge1", a1, w1}, {"hinge2", a2, w2}});
  const ConsistencyReport r =
      make_consistent(model.system, model.initial, InconsistentPolicy::Project, 1e-13, rows);
  EXPECT_GT(r.position_moved, 0.1);
  EXPECT_GT(r.iterations, 1);
  model.consistency = r;
  Simulation sim(std::move(model));

  const JointState j1 = sim.joint_state("hinge1"), j2 = sim.joint_state("hinge2");
  EXPECT_NEAR(j1.position[0], a1, 1e-12);
  EXPECT_NEAR(j2.position[0], a2, 1e-12);
  EXPECT_NEAR(j1.rate[0], w1, 1e-12);
  EXPECT_NEAR(j2.rate[0], w2, 1e-12);
  EXPECT_LT(max_abs(sim.position_residuals()), 1e-13);
  EXPECT_LT(max_abs(sim.velocity_residuals()), 1e-13);
  // Rod 2's proximal end is rod 1's tip: L (cos phi1, 0, sin phi1), moving
  // at L w1 (-sin phi1, 0, cos phi1).
  const BodyState rod2 = sim.body_state("rod2");
  EXPECT_NEAR((rod2.position - Vector3(std::cos(a1), 0, std::sin(a1))).norm(), 0.0, 1e-12);
  EXPECT_NEAR((rod2.velocity - w1 * Vector3(-std::sin(a1), 0, std::cos(a1))).norm(), 0.0, 1e-12);
  EXPECT_NEAR(sim.body_state("rod2").angular_velocity.y(), -(w1 + w2), 1e-12);

  Model again = load_model(HAMILTON_MODELS_DIR "/S2_double_pendulum.yaml");
  make_consistent(again.system, again.initial, InconsistentPolicy::Project, 1e-13,
                  held(again.system, {{"hinge1", a1, w1}, {"hinge2", a2, w2}}));
  EXPECT_LT(energy_drift_after_1000_steps(std::move(again)), 1e-9 * 19.62);
}

// The crank-rocker S4 (a = 0.3, b = 1, c = 0.8, d = 1 m) set by its crank
// angle alone, including angles next to +-pi where atan2 wraps.
TEST(JointTargets, FourBarByCrankAngleClosesTheLoop) {
  for (const double theta :
       {2.5, std::numbers::pi, std::numbers::pi - 1e-3, -std::numbers::pi + 1e-3, -0.4}) {
    Model model = load_model(HAMILTON_MODELS_DIR "/S4_fourbar.yaml");
    make_consistent(model.system, model.initial, InconsistentPolicy::Project, 1e-13,
                    held(model.system, {{"A", theta, 1.0}}));
    Simulation sim(std::move(model));
    EXPECT_LT(max_abs(sim.position_residuals()), 1e-12) << theta;
    EXPECT_LT(max_abs(sim.velocity_residuals()), 1e-12) << theta;
    EXPECT_NEAR(std::remainder(sim.joint_state("A").position[0] - theta, 2 * std::numbers::pi), 0.0,
                1e-12);
    EXPECT_NEAR(sim.joint_state("A").rate[0], 1.0, 1e-12);
    // B on the crank circle; C at distance b from B and c from D.
    const Vector3 B = sim.body_state("coupler").position;
    EXPECT_NEAR((B - 0.3 * Vector3(std::cos(theta), 0, std::sin(theta))).norm(), 0.0, 1e-12);
    const Vector3 C = sim.body_state("rocker").position +
                      sim.body_state("rocker").orientation * Vector3(0.8, 0, 0);
    EXPECT_NEAR((C - B).norm(), 1.0, 1e-12);
  }
}

// Slider-crank (r = 0.2, l = 0.6 m): x_P = r cos t + sqrt(l^2 - r^2 sin^2 t).
// Its crank pivot is given by anchor and axis, so its angle counts from the
// file's pose, crank at 60 deg: t = angle + pi/3.
TEST(JointTargets, SliderCrankByCrankAngle) {
  Model model = load_model(HAMILTON_MODELS_DIR "/slider_crank.yaml");
  const double angle = 2.0, w = -3.0, r = 0.2, l = 0.6, t = angle + std::numbers::pi / 3;
  make_consistent(model.system, model.initial, InconsistentPolicy::Project, 1e-13,
                  held(model.system, {{"crank_pivot", angle, w}}));
  Simulation sim(std::move(model));
  const double s = std::sqrt(l * l - r * r * std::sin(t) * std::sin(t));
  EXPECT_NEAR(sim.joint_state("slide").position[0], r * std::cos(t) + s, 1e-12);
  // dx/dt = -r w sin t - r^2 w sin t cos t / s.
  EXPECT_NEAR(sim.joint_state("slide").rate[0],
              -r * w * std::sin(t) - r * r * w * std::sin(t) * std::cos(t) / s, 1e-12);
  EXPECT_LT(max_abs(sim.position_residuals()), 1e-12);
}

TEST(JointTargets, TargetOutOfReachNamesTheJoint) {
  Model model = load_model(HAMILTON_MODELS_DIR "/slider_crank.yaml");
  // The slider cannot get further than r + l = 0.8 m from the crank pivot.
  try {
    make_consistent(model.system, model.initial, InconsistentPolicy::Project, 1e-13,
                    held(model.system, {{"slide", 1.0, std::nullopt}}));
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("joint 'slide': displacement 1 m cannot be reached"),
              std::string::npos)
        << e.what();
  }
  // Two crank angles on a one-degree-of-freedom loop contradict each other.
  Model again = load_model(HAMILTON_MODELS_DIR "/S4_fourbar.yaml");
  try {
    make_consistent(again.system, again.initial, InconsistentPolicy::Project, 1e-13,
                    held(again.system, {{"A", 1.0, std::nullopt}, {"D", 0.0, std::nullopt}}));
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("joint 'A': angle 1 rad, joint 'D': angle 0 rad cannot"),
              std::string::npos)
        << e.what();
  }
}

TEST(JointTargets, JointWithoutCoordinatesIsRefused) {
  Model model = load_model(HAMILTON_MODELS_DIR "/S4_fourbar.yaml");
  // C is an in_plane_revolute: it has an angle; a coordinate index past it has none.
  EXPECT_THROW(held_joint_target({model.system.find_constraint("C"), 3, 0.0, std::nullopt}, 0.0),
               ModelError);
}

}  // namespace
}  // namespace hamilton
