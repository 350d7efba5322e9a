// Contacts and joint limits (docs/theory.md, unilateral constraints): the
// bouncing ball against the closed form of free flight and Newton's
// restitution, a pendulum against its stop, the Panda's URDF limits.

#include <gtest/gtest.h>

#include <cmath>

#include "joints/joint_limit.hpp"
#include "model/yaml_loader.hpp"
#include "support/contact_run.hpp"

namespace hamilton {
namespace {

std::string model_path(const std::string& name) {
  return std::string(HAMILTON_MODELS_DIR) + "/" + name;
}

// A 1 m rod of 1 kg on a hinge about -y at the world origin, horizontal at
// t = 0, with stops at [-0.5, 1.0] rad; `body_extra` and `limit_extra` are
// appended to the rod's and the hinge's fields.
std::string rod_with_stops(const std::string& body_extra, const std::string& limit_extra,
                           bool gravity) {
  std::string text = R"(
bodies:
  - {name: rod, type: rigid_body, mass: 1.0, centre_of_mass: [0.5, 0, 0],
     inertia: {ixx: 5e-7, iyy: 0.0833333333333333, izz: 0.0833333333333333},
     position: [0, 0, 0], orientation: {rpy: [0, 0, 0]})" +
                     body_extra + R"(}
joints:
  - {name: hinge, type: revolute, bodies: [world, rod], frame_A: {axis: [0, -1, 0]},
     frame_B: {axis: [0, -1, 0]}, limits: [-0.5, 1.0])" +
                     limit_extra + "}\n";
  if (gravity) text += "effects:\n  - {type: gravity, acceleration: [0, 0, -9.81]}\n";
  return text;
}

using testing::ContactRun;
using testing::run;

// e = 1: each impact is located to round-off inside its step (free flight
// under constant gravity is integrated exactly by the endpoint step, so the
// impact times and speeds are the closed form's), the velocity jump keeps
// the kinetic energy, and the discrete energy stays at round-off.
TEST(BouncingBall, ElasticKeepsTheEnergyOverAHundredBounces) {
  const Model model = load_model(model_path("bouncing_ball.yaml"));
  const ContactRun r = run(model, 41.0, 1e-3);
  ASSERT_TRUE(r.summary.completed);
  const double g = 9.81, h0 = 0.2;  // the model's drop height above the ground (m)
  const double t1 = std::sqrt(2 * h0 / g), v1 = std::sqrt(2 * g * h0);
  ASSERT_GE(r.events.size(), 100u);
  // Impacts at t1, 3 t1, 5 t1, ... up to 41 s.
  EXPECT_EQ(r.summary.contacts->impacts, long(std::floor((41.0 / t1 - 1) / 2)) + 1);
  for (std::size_t k = 0; k < r.events.size(); ++k) {
    const ImpactEvent& e = r.events[k];
    EXPECT_NEAR(e.time, t1 * double(2 * k + 1), 1e-9) << "impact " << k;
    EXPECT_NEAR(e.approach_speed, v1, 1e-9) << "impact " << k;
    EXPECT_NEAR(e.kinetic_after, e.kinetic_before, 1e-14) << "impact " << k;
  }
  EXPECT_LT(r.max_energy_change, 1e-12);  // J
  EXPECT_GE(r.summary.contacts->min_gap, -1e-12);
}

// e = 0.8: every impact takes (1 - e^2)/2 m v^2, v the closed form's e^k v1;
// below the rest speed the ball stays on the ground, after finitely many
// bounces, at the closed form's rest time t1 (1 + 2 e/(1 - e)).
TEST(BouncingBall, InelasticLosesWhatTheRestitutionLawSaysAndComesToRest) {
  const Model model = load_model(model_path("bouncing_ball_inelastic.yaml"));
  const ContactRun r = run(model, 3.0, 1e-3);
  ASSERT_TRUE(r.summary.completed);
  const double g = 9.81, h0 = 0.2, m = 0.5, e = 0.8;
  const double t1 = std::sqrt(2 * h0 / g), v1 = std::sqrt(2 * g * h0);
  const double rest_speed = ContactOptions{}.rest_speed;
  // Bounce k (from 0) meets the ground at e^k v1; the first slower than the rest speed is plastic.
  const int bounces = int(std::ceil(std::log(v1 / rest_speed) / std::log(1 / e)));
  ASSERT_EQ(int(r.events.size()), bounces + 1);
  double t = t1, v = v1;
  for (std::size_t k = 0; k < r.events.size(); ++k) {
    const ImpactEvent& ev = r.events[k];
    const bool last = k + 1 == r.events.size();
    EXPECT_EQ(ev.came_to_rest, last);
    EXPECT_NEAR(ev.time, t, 1e-9) << "impact " << k;
    EXPECT_NEAR(ev.approach_speed, v, 1e-9) << "impact " << k;
    const double ee = last ? 0.0 : e;
    const double loss = 0.5 * (1 - ee * ee) * m * v * v;
    EXPECT_NEAR(ev.kinetic_before - ev.kinetic_after, loss, 1e-12 * (1 + loss)) << "impact " << k;
    EXPECT_NEAR(ev.predicted_loss, loss, 1e-12 * (1 + loss)) << "impact " << k;
    t += 2 * e * v / g;
    v *= e;
  }
  EXPECT_LT(r.events.back().time, t1 * (1 + 2 * e / (1 - e)));
  EXPECT_EQ(r.summary.contacts->rests, 1);
  // At rest on the ground: centre at r = 0.05 m, still, the contact force m g.
  EXPECT_NEAR(r.end.q[2], 0.05, 1e-12);
  EXPECT_NEAR(r.end.v[2], 0.0, 1e-12);
  // The energy left is m g r: all the drop's m g h0 went into the impacts.
  EXPECT_NEAR(r.summary.contacts->impact_loss, m * g * h0, 1e-12);
}

// A pendulum released horizontal falls onto a stop at -0.5 rad below the
// horizontal (e = 0, the default of a stop) and stays there: the angle
// never passes the stop, the impact takes the kinetic energy the fall gave
// (m g (L/2) sin 0.5), and it then rests with phi = 0 to round-off.
TEST(JointLimits, PendulumFallsOntoItsStopAndStaysThere) {
  const std::string text = rod_with_stops("", "", true);
  const Model model = load_yaml_model_from_string(text, "pendulum_stop.yaml");
  const Constraint* limit = model.system.find_constraint("hinge.limits");
  ASSERT_NE(limit, nullptr);
  ASSERT_TRUE(limit->is_unilateral());
  const auto& jl = dynamic_cast<const JointLimit&>(*limit);
  struct Track final : Observer {
    const JointLimit* jl;
    double lowest = 1e9;
    void on_step(const State& s, const Sample&, const MetricsAccumulator&) override {
      Vector q(jl->local_size());
      gather(*jl, s.q, q);
      lowest = std::min(lowest, jl->coordinate(q));
    }
  } track;
  track.jl = &jl;
  const ContactRun r = run(model, 1.5, 1e-3, &track);
  ASSERT_TRUE(r.summary.completed);
  ASSERT_GE(r.events.size(), 1u);
  const ImpactEvent& hit = r.events.front();
  const double drop = 9.81 * 0.5 * std::sin(0.5);  // J: m g (L/2) sin(0.5)
  // The discrete energy is exact up to the impact: what it takes is the fall's energy.
  EXPECT_NEAR(hit.kinetic_before, drop, 1e-9);
  EXPECT_NEAR(hit.kinetic_after, 0.0, 1e-9);
  EXPECT_GE(track.lowest, -0.5 - 1e-12);
  EXPECT_NEAR(track.lowest, -0.5, 1e-12);
  Vector q(jl.local_size());
  gather(jl, r.end.q, q);
  EXPECT_NEAR(jl.coordinate(q), -0.5, 1e-12);  // resting on the stop
  // Still: the angle's rate is zero; the velocities keep the endpoint step's
  // O(h^2) component off the constraints' tangent (docs/theory.md).
  Vector v(jl.local_size());
  gather(jl, r.end.v, v);
  Matrix Gm(2, jl.local_size());
  jl.jacobian(q, 0.0, Gm);
  EXPECT_NEAR((Gm * v)[0], 0.0, 1e-10);  // rad/s (measured 2.9e-12)
}

// The same pendulum with an elastic stop swings back up: energy at round-off.
TEST(JointLimits, ElasticStopKeepsTheEnergy) {
  const std::string text = rod_with_stops("", ", limit_restitution: 1.0", true);
  const Model model = load_yaml_model_from_string(text, "pendulum_elastic_stop.yaml");
  const ContactRun r = run(model, 5.0, 1e-3);
  ASSERT_TRUE(r.summary.completed);
  EXPECT_GE(r.summary.contacts->impacts, 5);
  EXPECT_LT(r.max_energy_change, 1e-12);  // J
  EXPECT_GE(r.summary.contacts->min_gap, -1e-12);
}

// Hard case: the ball starts on the ground moving into it, so the impact is
// at t = 0, before the first step: it bounces off elastically at once.
TEST(ContactHardCases, ImpactInTheFirstStep) {
  const std::string text = R"(
bodies:
  - {name: ball, type: particle, mass: 0.5, position: [0, 0, 0.05], velocity: [0.3, 0, -2.0]}
joints:
  - {name: ground, type: plane_contact, body: ball, radius: 0.05, restitution: 1.0}
effects:
  - {type: gravity, acceleration: [0, 0, -9.81]}
)";
  const Model model = load_yaml_model_from_string(text, "first_step_impact.yaml");
  const ContactRun r = run(model, 1.0, 1e-3);
  ASSERT_TRUE(r.summary.completed);
  ASSERT_GE(r.events.size(), 2u);
  EXPECT_EQ(r.events[0].time, 0.0);
  EXPECT_NEAR(r.events[0].approach_speed, 2.0, 1e-14);
  // Back down after 2 v / g with the same speed.
  EXPECT_NEAR(r.events[1].time, 2 * 2.0 / 9.81, 1e-9);
  EXPECT_NEAR(r.events[1].approach_speed, 2.0, 1e-9);
  EXPECT_LT(r.max_energy_change, 1e-12);  // J
}

// Hard case: a stop hit at 40 rad/s with a step of 10 ms (the rod turns
// 0.4 rad a step): the impact is still located inside the step, and the
// angle never passes the stop.
TEST(ContactHardCases, StopHitAtHighSpeedWithALargeStep) {
  const std::string text =
      rod_with_stops(", angular_velocity: [0, 40, 0]", ", limit_restitution: 0.5", false);
  const Model model = load_yaml_model_from_string(text, "fast_stop.yaml");
  const auto& jl = dynamic_cast<const JointLimit&>(*model.system.find_constraint("hinge.limits"));
  struct Track final : Observer {
    const JointLimit* jl;
    double lowest = 1e9, highest = -1e9;
    void on_step(const State& s, const Sample&, const MetricsAccumulator&) override {
      Vector q(jl->local_size());
      gather(*jl, s.q, q);
      lowest = std::min(lowest, jl->coordinate(q));
      highest = std::max(highest, jl->coordinate(q));
    }
  } track;
  track.jl = &jl;
  const ContactRun r = run(model, 1.0, 1e-2, &track);
  ASSERT_TRUE(r.summary.completed);
  EXPECT_GE(r.summary.contacts->impacts, 3);
  EXPECT_GE(track.lowest, -0.5 - 1e-12);
  EXPECT_LE(track.highest, 1.0 + 1e-12);
  // No gravity: each impact keeps e^2 of the kinetic energy, nothing else changes it.
  for (const ImpactEvent& e : r.events) {
    if (e.came_to_rest) continue;
    EXPECT_NEAR(e.kinetic_after, 0.25 * e.kinetic_before, 1e-9 * e.kinetic_before);
  }
}

}  // namespace
}  // namespace hamilton
