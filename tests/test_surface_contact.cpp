// Contacts with the library's curved surfaces (joints/surface_contact.*) and
// the grazing hard cases (docs/stability.md): a ball bouncing in the bowl,
// the bowl's particle held by its own weight through a one-sided contact
// (the same motion as the two-sided point_on_surface), a particle leaving
// the top of a sphere at the closed-form angle, a ball grazing a ceiling;
// a sphere (its gap through the closest point of the surface) rolling and
// sliding in the bowl against the small-oscillation frequencies.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "model/yaml_loader.hpp"
#include "support/contact_run.hpp"

namespace hamilton {
namespace {

using testing::ContactRun;
using testing::run;

std::string model_path(const std::string& name) {
  return std::string(HAMILTON_MODELS_DIR) + "/" + name;
}

// The times the sphere's centre crosses x = 0 moving towards -x (linear
// interpolation between step ends), and its largest |y| (the motion stays
// in the x-z plane).
struct Crossings final : Observer {
  double last_t = 0.0, last_x = 0.0, largest_y = 0.0;
  std::vector<double> times;
  void on_start(const System&, const State& s) override {
    last_t = s.t;
    last_x = s.q[0];
  }
  void on_step(const State& s, const Sample&, const MetricsAccumulator&) override {
    if (last_x > 0.0 && s.q[0] <= 0.0)
      times.push_back(last_t + (s.t - last_t) * last_x / (last_x - s.q[0]));
    largest_y = std::max(largest_y, std::abs(s.q[1]));
    last_t = s.t;
    last_x = s.q[0];
  }
};

// The mean period between the crossings (s).
double mean_period(const std::vector<double>& t) {
  return (t.back() - t.front()) / static_cast<double>(t.size() - 1);
}

// models/sphere_in_bowl.yaml: a solid sphere (r = 0.1 m) released near the
// bottom of the bowl of curvature radius R = 1 m. Its centre moves on the
// surface parallel to the bowl at r (radius R - r at the bottom); rolling,
// its kinetic energy is 7/5 (m v^2 / 2), so small oscillations run at
// w = sqrt(5 g / (7 (R - r))); frictionless, the sphere does not turn and
// swings at sqrt(g / (R - r)), 18 % faster. The amplitude (2 cm) shifts
// both by about (A / R)^2 ~ 4e-4 (measured: +1.1e-4 each). Rolling does no work and the normal
// force none either: the energy is exact, never rising.
TEST(SurfaceContact, SphereRollsInTheBowlAtTheRollingFrequency) {
  constexpr double kG = 9.81, kPi = 3.14159265358979323846, R = 1.0, r = 0.1;
  for (const bool rolling : {true, false}) {
    SCOPED_TRACE(rolling ? "rolling (mu = 0.5)" : "frictionless");
    Model model = load_model(model_path("sphere_in_bowl.yaml"));
    if (!rolling) {
      std::ifstream f(model_path("sphere_in_bowl.yaml"));
      ASSERT_TRUE(f);
      std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
      const auto at = text.find("friction: 0.5");
      ASSERT_NE(at, std::string::npos);
      text.replace(at, 13, "friction: 0.0");
      model = load_yaml_model_from_string(text, "sphere_in_bowl_frictionless.yaml");
    }
    Crossings crossings;
    const ContactRun run_ = run(model, rolling ? 4.6 : 4.0, 1e-3, &crossings);
    ASSERT_TRUE(run_.summary.completed);
    ASSERT_GE(crossings.times.size(), 2u);
    const double w = rolling ? std::sqrt(5.0 * kG / (7.0 * (R - r))) : std::sqrt(kG / (R - r));
    const double period = mean_period(crossings.times), expected = 2.0 * kPi / w;
    std::printf(
        "[ measured ] sphere in the bowl, %s: period %.6f s (small oscillations %.6f s, %+.2e), "
        "max |dE| %.1e J, largest rise %.1e J, slides %ld\n",
        rolling ? "rolling" : "frictionless", period, expected, period / expected - 1.0,
        run_.max_energy_change, run_.largest_rise, run_.summary.contacts->slides);
    EXPECT_NEAR(period / expected, 1.0, 5e-4);
    EXPECT_LT(run_.max_energy_change, 1e-12);  // J, of about 1 J
    EXPECT_LT(run_.largest_rise, 1e-13);
    EXPECT_EQ(run_.summary.contacts->slides, 0);
    EXPECT_EQ(run_.summary.contacts->releases, 0);  // in contact all along
    EXPECT_LT(crossings.largest_y, 1e-12);          // in the x-z plane
  }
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
