// Coulomb friction at contacts (docs/theory.md, Coulomb friction): a block
// on an incline against the closed forms of sliding, sticking and stopping;
// the energy never rises at a step and what it loses is the friction work
// the step reports.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "hamilton/hamilton_scheme.hpp"
#include "model/yaml_loader.hpp"
#include "support/contact_run.hpp"
#include "support/contact_step_jacobian.hpp"
#include "support/model_texts.hpp"

namespace hamilton {
namespace {

using testing::ContactRun;
using testing::run;

constexpr double kG = 9.81;  // m/s^2
constexpr double kPi = 3.14159265358979323846;

// A 2 kg block (a particle: it slides without turning) at the origin on an
// incline through the origin rising at `degrees` along +x, with Coulomb's
// `mu`, moving at `v0` along the slope (> 0: up).
struct Incline {
  double angle, mu, v0;
  double m = 2.0;
  Vector3 up() const { return {std::cos(angle), 0.0, std::sin(angle)}; }
  Vector3 normal() const { return {-std::sin(angle), 0.0, std::cos(angle)}; }
  std::string text() const {
    using testing::yaml_vector;
    return "bodies:\n  - {name: block, type: particle, mass: " + std::to_string(m) +
           ", position: [0, 0, 0], velocity: " + yaml_vector(v0 * up()) +
           "}\n"
           "joints:\n  - {name: slope, type: plane_contact, body: block, normal: " +
           yaml_vector(normal()) + ", friction: " + std::to_string(mu) +
           "}\n"
           "effects:\n  - {type: gravity, acceleration: [0, 0, -9.81]}\n";
  }
  // Distance along the slope (m, > 0 up) at the end state.
  double along(const State& s) const { return s.q.head<3>().dot(up()); }
  double off(const State& s) const { return s.q.head<3>().dot(normal()); }
};

Incline incline(double degrees, double mu, double v0) { return {degrees * kPi / 180.0, mu, v0}; }

// What every frictional run must show: no step gains energy, and the energy
// lost is the friction work reported (plus the kinetic energy of a stop).
void expect_dissipative(const ContactRun& r, double tolerance = 1e-12) {
  ASSERT_TRUE(r.summary.completed);
  EXPECT_LE(r.largest_rise, tolerance);  // J
  EXPECT_NEAR(-r.final_energy_change, r.summary.contacts->friction_work, tolerance);
  EXPECT_GE(r.summary.contacts->friction_work, -tolerance);
}

// tan a > mu: the block slides down from rest at g (sin a - mu cos a), and
// friction takes mu m g cos a per metre. The endpoint step integrates the
// constant forces of a slide exactly, so the closed form holds to round-off.
TEST(Friction, BlockSlidesDownAnInclineAtTheClosedFormAcceleration) {
  const Incline in = incline(30.0, 0.3, 0.0);
  const Model model = load_yaml_model_from_string(in.text(), "slide.yaml");
  const double T = 1.0;
  const ContactRun r = run(model, T, 1e-3);
  expect_dissipative(r);
  const double a = kG * (std::sin(in.angle) - in.mu * std::cos(in.angle));
  EXPECT_NEAR(in.along(r.end), -0.5 * a * T * T, 1e-10);
  EXPECT_NEAR(r.end.v.dot(in.up()), -a * T, 1e-9);
  EXPECT_NEAR(in.off(r.end), 0.0, 1e-14);
  EXPECT_NEAR(r.summary.contacts->friction_work,
              in.mu * in.m * kG * std::cos(in.angle) * 0.5 * a * T * T, 1e-10);
  EXPECT_EQ(r.summary.contacts->slides, 1);  // sticks at rest, slides once, and for good
}

// tan a <= mu: the block stays where it is put, held by a tangential force
// m g sin a inside the cone; sticking does no work.
TEST(Friction, BlockSticksWhenTanAIsAtMostMu) {
  const Incline in = incline(20.0, 0.5, 0.0);
  const Model model = load_yaml_model_from_string(in.text(), "stick.yaml");
  const ContactRun r = run(model, 1.0, 1e-3);
  expect_dissipative(r);
  EXPECT_LT(r.end.q.head<3>().norm(), 1e-14);
  EXPECT_LT(r.end.v.norm(), 1e-12);
  EXPECT_EQ(r.summary.contacts->slides, 0);
  EXPECT_LT(std::abs(r.summary.contacts->friction_work), 1e-14);
}

// Thrown up a slope it can rest on: decelerates at g (sin a + mu cos a),
// stops after v0^2 / (2 g (sin a + mu cos a)) and stays (tan a < mu).
// Thrown down it: decelerates at g (mu cos a - sin a). The stop falls
// inside a step, where the slide's law switches to sticking: the distance
// holds to O(h^2 g).
TEST(Friction, BlockThrownAlongAnInclineStopsAtTheClosedFormDistance) {
  for (double v0 : {3.0, -2.0}) {
    const Incline in = incline(20.0, 0.5, v0);
    const Model model = load_yaml_model_from_string(in.text(), "throw.yaml");
    const double s = std::sin(in.angle), c = std::cos(in.angle);
    const double decel = kG * (v0 > 0 ? s + in.mu * c : in.mu * c - s);
    const double stop = v0 * std::abs(v0) / (2 * decel), t_stop = std::abs(v0) / decel;
    const ContactRun r = run(model, t_stop + 0.5, 1e-3);
    expect_dissipative(r);
    EXPECT_NEAR(in.along(r.end), stop, 1e-5) << "v0 = " << v0;
    EXPECT_LT(r.end.v.norm(), 1e-9) << "v0 = " << v0;  // at rest: the stop took the velocity
    // What the block lost: its kinetic energy and (up) gained potential.
    const double lost = 0.5 * in.m * v0 * v0 - in.m * kG * s * stop;
    EXPECT_NEAR(r.summary.contacts->friction_work, lost, 1e-3 * lost) << "v0 = " << v0;
  }
}

// tan a > mu, thrown up: up at g (sin a + mu cos a) until it stops, then down
// at g (sin a - mu cos a). The turn falls inside a step, which sticks (the
// unique solution of the discrete law there) and ends at rest: the turn is
// taken at a step end, so the position errs by less than one step of the
// slide back (first order in h at the switch, exact slides on either side).
TEST(Friction, BlockThrownUpASteepInclineComesBackDown) {
  const Incline in = incline(30.0, 0.3, 2.0);
  const Model model = load_yaml_model_from_string(in.text(), "up_and_down.yaml");
  const double s = std::sin(in.angle), c = std::cos(in.angle);
  const double up = kG * (s + in.mu * c), down = kG * (s - in.mu * c);
  const double t_stop = in.v0 / up, top = in.v0 * in.v0 / (2 * up);
  const double T = 1.0;
  const double back = 0.5 * down * (T - t_stop) * (T - t_stop);
  double error[2];
  for (int k = 0; k < 2; ++k) {
    const double h = k == 0 ? 1e-3 : 1e-4;
    const ContactRun r = run(model, T, h);
    expect_dissipative(r);
    error[k] = in.along(r.end) - (top - back);
    EXPECT_LT(std::abs(error[k]), h * down * (T - t_stop)) << "h = " << h;
    EXPECT_NEAR(r.end.v.dot(in.up()), -down * (T - t_stop), h * down) << "h = " << h;
  }
  EXPECT_GT(std::abs(error[0] / error[1]), 3.0);  // first order at the turn
}

// The step's Newton matrix with a contact sticking and sliding against
// central differences of its residual: a rigid body's corner on a tilted
// plane, the slip in a general direction (both tangents mixed), at random
// unknowns (the sliding law's d lambda_t / d lambda_n entries included).
TEST(Friction, StepJacobianMatchesFiniteDifferencesWhileStickingAndSliding) {
  const Model model = load_yaml_model_from_string(
      "bodies:\n  - {name: r, type: rigid_body, mass: 1.5, inertia: {ixx: 0.1, iyy: 0.2, izz: "
      "0.25},\n     position: [0.2, 0.1, 0.5], orientation: {rpy: [0.5, 0.2, -0.4]}, velocity: "
      "[0.3, -0.7, 0.1], angular_velocity: [1, 0, 0.5]}\n"
      "joints:\n  - {name: c, type: plane_contact, body: r, point: [0.1, -0.2, 0.05], friction: "
      "0.4,\n     plane_point: [0, 0, -0.2], normal: [0.1, -0.3, 1]}\n"
      "effects:\n  - {type: gravity, acceleration: [0, 0, -9.81]}\n",
      "corner.yaml");
  std::mt19937 rng(7);
  for (UnilateralMode mode : {UnilateralMode::Held, UnilateralMode::Sliding})
    EXPECT_LT(testing::contact_step_jacobian_error(model, mode, rng), 1e-6)
        << (mode == UnilateralMode::Held ? "sticking" : "sliding");
}

}  // namespace
}  // namespace hamilton
