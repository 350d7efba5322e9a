// A coupler on an angle leader that turns through +-pi (joints/joint_coupler.hpp):
// a fractional ratio p/k (k <= 4) is wrapped modulo 2 pi / k and follows the
// leader round and round; another ratio breaks at the step that takes the
// leader through pi, and says so with a warning when the model is loaded.
//
// Two disks on parallel z hinges, no gravity, the leader spun up: the
// projection onto w_f = r w_l gives w_l = spin / (1 + r^2) rad/s (equal
// inertias), constant afterwards, so theta_l = w_l t (unwrapped).

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "hamilton/logging.hpp"
#include "hamilton/simulation.hpp"
#include "model/yaml_loader.hpp"

namespace hamilton {
namespace {

using ::testing::HasSubstr;

std::string gear_model(double ratio, double spin) {
  std::ostringstream s;
  s.precision(17);
  s << "bodies:\n"
       "  - {name: a, type: rigid_body, mass: 1.0, inertia: {ixx: 0.01, iyy: 0.01, izz: 0.015},\n"
       "     position: [0, 0, 0], angular_velocity: [0, 0, "
    << spin
    << "]}\n"
       "  - {name: b, type: rigid_body, mass: 1.0, inertia: {ixx: 0.01, iyy: 0.01, izz: 0.015},\n"
       "     position: [1, 0, 0]}\n"
       "joints:\n"
       "  - {name: ja, type: revolute, bodies: [world, a], anchor: [0, 0, 0], axis: [0, 0, 1]}\n"
       "  - {name: jb, type: revolute, bodies: [world, b], anchor: [1, 0, 0], axis: [0, 0, 1]}\n"
       "  - {name: gear, type: coupler, follower: jb, leader: ja, ratio: "
    << ratio << "}\n";
  return s.str();
}

// The model and what the logger said while loading it.
Model load_logged(double ratio, double spin, std::string& log) {
  std::ostringstream captured;
  auto old_sinks = logger()->sinks();
  logger()->sinks() = {std::make_shared<spdlog::sinks::ostream_sink_mt>(captured)};
  Model m = load_yaml_model_from_string(gear_model(ratio, spin), "gear.yaml");
  logger()->sinks() = old_sinks;
  log = captured.str();
  return m;
}

TEST(CouplerWrap, FractionalRatioFollowsTheLeaderThroughPi) {
  for (const double ratio : {0.5, -2.0 / 3.0}) {
    std::string log;
    Simulation sim(load_logged(ratio, 30.0, log));
    EXPECT_THAT(log, Not(HasSubstr("the relation holds only while"))) << ratio;
    const double w = 30.0 / (1.0 + ratio * ratio);
    // The leader's angle unwrapped step by step over 1 s.
    double unwrapped = 0.0, previous = sim.joint_state("ja").position[0], worst = 0.0;
    for (int i = 0; i < 1000; ++i) {
      ASSERT_TRUE(sim.step().ok()) << ratio << " step " << i;
      const double now = sim.joint_state("ja").position[0];
      unwrapped += std::remainder(now - previous, 2 * std::numbers::pi);
      previous = now;
      const double follower = sim.joint_state("jb").position[0];
      worst = std::max(
          worst, std::abs(std::remainder(follower - ratio * unwrapped, 2 * std::numbers::pi)));
    }
    EXPECT_GT(unwrapped, std::numbers::pi + 1.0) << ratio;  // through pi at least once
    EXPECT_LT(worst, 1e-12) << ratio;
    // Constant rate, up to the scheme's O(dt^2) phase error ((w dt)^2 / 12 relative).
    EXPECT_NEAR(unwrapped, w * sim.time(), 1e-4 * w * sim.time()) << ratio;
    EXPECT_LT(std::abs(sim.energy_change()), 1e-12) << ratio;
  }
}

// 0.37 = 37/100: no small denominator. The relation holds until the leader
// reaches pi at t* = pi / w_l, and the step that contains t* breaks it.
TEST(CouplerWrap, OtherRatiosBreakAtTheStepThroughPiWithAWarning) {
  const double ratio = 0.37;
  std::string log;
  Model model = load_logged(ratio, 10.0, log);
  EXPECT_THAT(log, HasSubstr("joint 'gear' (coupler): the relation holds only while the leader "
                             "angle 'ja.angle' stays inside (-pi, pi)"));
  SimulationOptions o = Simulation::options_of(model);
  o.energy_limit = 1e-6;
  Simulation sim(std::move(model), o);
  const double t_star = std::numbers::pi / (10.0 / (1.0 + ratio * ratio));
  const RunResult r = sim.run(1.0);
  ASSERT_FALSE(r.completed());
  const double dt = o.dt;
  // Steps up to the one before t* are fine; the step containing t* fails.
  EXPECT_EQ(r.steps, static_cast<long>(std::floor(t_star / dt))) << r.last.reason;
}

}  // namespace
}  // namespace hamilton
