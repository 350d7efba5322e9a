// Contacts with the library's curved surfaces (joints/surface_contact.*) and
// the grazing hard cases (docs/stability.md): a ball bouncing in the bowl,
// the bowl's particle held by its own weight through a one-sided contact
// (the same motion as the two-sided point_on_surface), a particle leaving
// the top of a sphere at the closed-form angle, a ball grazing a ceiling.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "model/yaml_loader.hpp"
#include "support/contact_run.hpp"

namespace hamilton {
namespace {

using testing::ContactRun;
using testing::run;

std::string model_path(const std::string& name) {
  return std::string(HAMILTON_MODELS_DIR) + "/" + name;
}

// Elastic bounces off the curved wall: each impact located inside its step,
// the normal velocity reversed, the energy at round-off over the run.
TEST(SurfaceContact, BallBouncesInTheBowlKeepingTheEnergy) {
  const Model model = load_model(model_path("ball_in_bowl.yaml"));
  const ContactRun r = run(model, 5.0, 1e-3);
  ASSERT_TRUE(r.summary.completed);
  EXPECT_GE(r.summary.contacts->impacts, 5);
  EXPECT_LT(r.max_energy_change, 1e-12);  // J, of 9.81 J
  EXPECT_GE(r.summary.contacts->min_gap, -1e-12);
  for (const ImpactEvent& e : r.events) EXPECT_NEAR(e.kinetic_after, e.kinetic_before, 1e-12);
}

// The paper's bowl with the particle on a one-sided contact instead of the
// two-sided point_on_surface: its weight presses it into the bowl all along,
// so the row stays active and the motion is the bowl's to round-off.
TEST(SurfaceContact, TheBowlsParticleStaysInContactAndMovesAsOnTheTwoSidedJoint) {
  const std::string start =
      "bodies:\n  - {name: particle, type: particle, mass: 1, position: [1, 0, 0.5], velocity: "
      "[0, 0.2, 0]}\n"
      "effects:\n  - {type: gravity, acceleration: [0, 0, -9.81]}\n"
      "joints:\n  - {name: bowl, body: particle, surface: {type: paraboloid, a: 0.5, b: 0.5}, ";
  const Model one_sided =
      load_yaml_model_from_string(start + "type: surface_contact}\n", "one_sided.yaml");
  const Model two_sided =
      load_yaml_model_from_string(start + "type: point_on_surface}\n", "two_sided.yaml");
  const ContactRun a = run(one_sided, 2.0, 1e-3);
  ASSERT_TRUE(a.summary.completed);
  SchemeSpec spec;
  auto scheme = make_scheme(two_sided.system, spec);
  RunOptions o;
  o.dt = 1e-3;
  o.duration = 2.0;
  ASSERT_TRUE(simulate(two_sided.system, *scheme, two_sided.initial.state, o).completed);
  EXPECT_EQ(a.summary.contacts->impacts, 0);
  EXPECT_EQ(a.summary.contacts->releases, 0);
  EXPECT_LT((a.end.q - scheme->state().q).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((a.end.v - scheme->state().v).cwiseAbs().maxCoeff(), 1e-11);
  EXPECT_LT(a.max_energy_change, 1e-12);
}

// Hard case, grazing: a particle started at the top of a sphere (radius R)
// at speed v0 slides down its outside and leaves it tangentially, the gap
// opening from zero with zero normal speed, where the normal force vanishes:
// cos(theta) = (v0^2 / (g R) + 2) / 3. No impact, no Newton failure, the
// energy exact through the release.
TEST(ContactHardCases, GrazingDepartureFromASphereAtTheClosedFormAngle) {
  const double R = 1.0, v0 = 1.0, g = 9.81;
  const std::string text =
      "bodies:\n  - {name: p, type: particle, mass: 1, position: [0, 0, 1], velocity: [1, 0, 0]}\n"
      "joints:\n  - {name: dome, type: surface_contact, body: p, surface: {type: sphere, radius: "
      "1}}\n"
      "effects:\n  - {type: gravity, acceleration: [0, 0, -9.81]}\n";
  const Model model = load_yaml_model_from_string(text, "dome.yaml");
  struct Departure final : Observer {
    double angle = -1.0;  // the polar angle at the last step end still on the sphere
    bool left = false;
    void on_step(const State& s, const Sample&, const MetricsAccumulator&) override {
      const Vector3 x = s.q.head<3>();
      if (left) return;
      if (x.norm() - 1.0 > 1e-12) {
        left = true;
        return;
      }
      angle = std::acos(x.z() / x.norm());
    }
  } departure;
  const ContactRun r = run(model, 0.8, 1e-3, &departure);
  ASSERT_TRUE(r.summary.completed);
  ASSERT_TRUE(departure.left);
  EXPECT_NEAR(departure.angle, std::acos((v0 * v0 / (g * R) + 2) / 3), 5e-3);  // rad
  EXPECT_EQ(r.summary.contacts->impacts, 0);
  EXPECT_EQ(r.summary.contacts->releases, 1);
  EXPECT_LT(r.max_energy_change, 1e-12);
}

// Hard case, grazing: a ball thrown up so that the top of its flight just
// touches a ceiling (the gap's minimum is zero, the normal speed zero
// there), at a step end. Exactly touching: no impact. Reaching 1e-9 m past
// it: one impact far below the rest speed, plastic, and released at once
// (gravity pulls the ball away), losing m v^2/2 with v = sqrt(2 g 1e-9);
// the ball then falls from rest at the ceiling.
TEST(ContactHardCases, GrazingTheCeilingAtTheTopOfAFlight) {
  const double g = 9.81, t_top = 0.3, w0 = g * t_top, top = w0 * w0 / (2 * g);
  for (double past : {0.0, 1e-9}) {
    char text[512];
    std::snprintf(text, sizeof text,
                  "bodies:\n  - {name: ball, type: particle, mass: 1, position: [0, 0, 0], "
                  "velocity: [1, 0, %.17g]}\n"
                  "joints:\n  - {name: ceiling, type: plane_contact, body: ball, plane_point: [0, "
                  "0, %.17g], normal: [0, 0, -1]}\n"
                  "effects:\n  - {type: gravity, acceleration: [0, 0, -9.81]}\n",
                  w0, top - past);
    const Model model = load_yaml_model_from_string(text, "ceiling.yaml");
    const ContactRun r = run(model, 0.6, 1e-3);
    ASSERT_TRUE(r.summary.completed) << "past " << past;
    EXPECT_GE(r.summary.contacts->min_gap, -1e-12) << "past " << past;
    EXPECT_LE(r.largest_rise, 1e-13) << "past " << past;
    if (past == 0.0) {
      EXPECT_EQ(r.summary.contacts->impacts, 0);
      EXPECT_LT(r.max_energy_change, 1e-12);
    } else {
      EXPECT_EQ(r.summary.contacts->impacts, 1);
      EXPECT_EQ(r.summary.contacts->rests, 1);
      EXPECT_LE(r.summary.contacts->impact_loss, 2 * g * past);  // J, m v^2 / 2 = m g past
      // Stopped at the ceiling at t_i = t_top - sqrt(2 past / g), then falling from rest.
      const double t_i = t_top - std::sqrt(2 * past / g), fall = 0.6 - t_i;
      EXPECT_NEAR(r.events.front().time, t_i, 1e-9);
      EXPECT_NEAR(r.end.q[2], top - past - 0.5 * g * fall * fall, 1e-9);
    }
  }
}

}  // namespace
}  // namespace hamilton
