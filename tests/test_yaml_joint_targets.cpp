// `initial: joint_positions / joint_velocities` of a native YAML model
// (libhamilton/model/yaml_joint_targets.hpp): the loaded state is at the
// given joint coordinates, and every bad entry is one line at its place.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "hamilton/errors.hpp"
#include "hamilton/simulation.hpp"
#include "model/yaml_loader.hpp"
#include "support/model_error.hpp"
#include "support/model_texts.hpp"

namespace hamilton {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::StartsWith;

// The rod and ball (support/model_texts.hpp), then its initial block.
const std::string kBase = std::string(testing::kRodAndBall) + "initial:\n";

std::string error_of(const std::string& initial) { return testing::error_of(kBase + initial); }

TEST(YamlJointTargets, StateIsAtTheGivenJointCoordinates) {
  const double angle = 2.9, rate = -1.5;
  std::ostringstream s;
  s << kBase << "  joint_positions: {hinge: " << angle << "}\n"
    << "  joint_velocities: {hinge: " << rate << "}\n";
  Simulation sim(load_yaml_model_from_string(s.str(), "inline.yaml"));
  EXPECT_NEAR(sim.joint_state("hinge").position[0], angle, 1e-12);
  EXPECT_NEAR(sim.joint_state("hinge").rate[0], rate, 1e-12);
  EXPECT_LT(sim.position_residuals().cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_LT(sim.velocity_residuals().cwiseAbs().maxCoeff(), 1e-13);
  // The rod at phi = angle about -y: its tip at (cos, 0, sin), moving at rate.
  const BodyState rod = sim.body_state("rod");
  EXPECT_NEAR(
      (rod.orientation * Vector3(1, 0, 0) - Vector3(std::cos(angle), 0, std::sin(angle))).norm(),
      0.0, 1e-12);
  EXPECT_NEAR(rod.angular_velocity.y(), -rate, 1e-12);
}

// models/double_pendulum_by_joint_angles.yaml: S2 given by hinge angles.
TEST(YamlJointTargets, DoublePendulumModelFile) {
  Simulation sim = Simulation::load(HAMILTON_MODELS_DIR "/double_pendulum_by_joint_angles.yaml");
  const double a1 = -std::acos(0.5), a2 = std::atan(1.0);
  EXPECT_NEAR(sim.joint_state("hinge1").position[0], a1, 1e-12);
  EXPECT_NEAR(sim.joint_state("hinge2").position[0], a2, 1e-12);
  EXPECT_NEAR(sim.joint_state("hinge1").rate[0], 1.0, 1e-12);
  EXPECT_NEAR(sim.joint_state("hinge2").rate[0], -2.0, 1e-12);
  // Rod 2's far end: (cos a1 + cos(a1 + a2), 0, sin a1 + sin(a1 + a2)).
  const BodyState rod2 = sim.body_state("rod2");
  const Vector3 tip = rod2.position + rod2.orientation * Vector3(1, 0, 0);
  EXPECT_NEAR(
      (tip - Vector3(std::cos(a1) + std::cos(a1 + a2), 0, std::sin(a1) + std::sin(a1 + a2))).norm(),
      0.0, 1e-12);
  for (int i = 0; i < 1000; ++i) ASSERT_TRUE(sim.step().ok());
  // The endpoint scheme conserves energy to round-off.
  EXPECT_LT(std::abs(sim.energy_change()), 1e-12);
}

// A `free` entry that only an `initial:` target fixes: a slider on a
// prismatic joint along world x with its x position and rate left free is
// placed by the slide's target (displacement 0.3 m at 0.5 m/s), not refused
// as undetermined; without the target it is refused.
TEST(YamlJointTargets, FreeEntryFixedOnlyByATargetIsSolved) {
  const std::string slider = R"(
bodies:
  - name: slider
    type: rigid_body
    mass: 2.0
    inertia: {ixx: 0.1, iyy: 0.2, izz: 0.25}
    position: [free, 0, 0]
    velocity: [free, 0, 0]
joints:
  - {name: slide, type: prismatic, bodies: [world, slider], anchor: [0, 0, 0], axis: [1, 0, 0]}
)";
  Simulation sim(load_yaml_model_from_string(
      slider + "initial:\n  joint_positions: {slide: 0.3}\n  joint_velocities: {slide: 0.5}\n",
      "slider.yaml"));
  EXPECT_NEAR(sim.body_state("slider").position.x(), 0.3, 1e-14);
  EXPECT_NEAR(sim.body_state("slider").velocity.x(), 0.5, 1e-14);
  EXPECT_NEAR(sim.joint_state("slide").position[0], 0.3, 1e-14);
  try {
    load_yaml_model_from_string(slider, "slider.yaml");
    ADD_FAILURE() << "an undetermined free entry was accepted";
  } catch (const ModelFileError& e) {
    EXPECT_THAT(e.what(), AllOf(StartsWith("slider.yaml:7:"),
                                HasSubstr("is not determined by the constraints")));
  }
}

TEST(YamlJointTargets, BadEntriesAreReportedWhereWritten) {
  EXPECT_THAT(error_of("  joint_positions: {hinj: 0.3}\n"),
              AllOf(StartsWith("bad.yaml:25:"), HasSubstr("no joint 'hinj' in the model"),
                    HasSubstr("did you mean 'hinge'?")));
  EXPECT_THAT(error_of("  joint_positions: {hinge: 0.3}\n  joint_velocities: {tie: 1.0}\n"),
              AllOf(StartsWith("bad.yaml:26:"),
                    HasSubstr("joint 'tie' (distance) has no joint coordinates")));
  EXPECT_THAT(error_of("  joint_positions: {hinge: [0.3, 0.1]}\n"),
              AllOf(StartsWith("bad.yaml:25:"),
                    HasSubstr("joint 'hinge' (revolute) has 1 coordinate (angle); got 2 values")));
  EXPECT_THAT(error_of("  joint_position: {hinge: 0.3}\n"),
              AllOf(StartsWith("bad.yaml:25:"), HasSubstr("joint_positions")));
  EXPECT_THAT(error_of("  joint_positions: {hinge: .nan}\n"), StartsWith("bad.yaml:25:"));
}

// A slide target out of reach: the slider-crank's slider is at most r + l =
// 0.8 m from the crank pivot.
TEST(YamlJointTargets, UnreachableTargetNamesTheJointAtTheBlock) {
  std::ifstream in(HAMILTON_MODELS_DIR "/slider_crank.yaml");
  std::stringstream text;
  text << in.rdbuf();
  int lines = 0;
  for (char c : text.str()) lines += c == '\n';
  const std::string file = text.str() + "initial:\n  joint_positions: {slide: 1.0}\n";
  try {
    load_yaml_model_from_string(file, "far.yaml");
    FAIL();
  } catch (const ModelFileError& e) {
    EXPECT_THAT(e.what(),
                AllOf(StartsWith("far.yaml:" + std::to_string(lines + 2) + ":"),
                      HasSubstr("joint 'slide': displacement 1 m cannot be reached: position "
                                "residual")))
        << e.what();
  }
}

}  // namespace
}  // namespace hamilton
