// The screw joint on models/screw_jack.yaml: a nut on a vertical screw under
// gravity descends with the constant acceleration of the closed form
// a = -g m p^2 / (m p^2 + I) (the model's comment derives it), turning by
// d / p, over three turns (through theta = +-pi each turn); the energy and
// the joint's rows hold. And a bad pitch is refused at its line.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "hamilton/errors.hpp"
#include "hamilton/hamilton_scheme.hpp"
#include "hamilton/simulator.hpp"
#include "joints/screw_joint.hpp"
#include "model/yaml_loader.hpp"

namespace hamilton {
namespace {

struct Track final : Observer {
  const System* system = nullptr;
  double worst_d = 0.0, worst_theta = 0.0, worst_rows = 0.0, unwrapped = 0.0, last_angle = 0.0;
  double a = 0.0, pitch = 0.0;
  void on_start(const System& s, const State&) override { system = &s; }
  void on_step(const State& s, const Sample&, const MetricsAccumulator&) override {
    const double d = s.q[2];  // the nut's origin (its centre of mass), world z
    const double exact = 0.5 * a * s.t * s.t;
    worst_d = std::max(worst_d, std::abs(d - exact));
    const Constraint& joint = *system->find_constraint("thread");
    const auto& screw = dynamic_cast<const ScrewJoint&>(joint);
    Vector q(joint.local_size()), v(joint.local_size()), pos(1), rate(1), g(joint.rows());
    for (int i = 0; i < joint.local_size(); ++i) {
      q[i] = s.q[joint.dofs()[static_cast<std::size_t>(i)]];
      v[i] = s.v[joint.dofs()[static_cast<std::size_t>(i)]];
    }
    screw.joint_coordinates(q, v, pos, rate);
    double step = pos[0] - last_angle;  // unwrap the reported angle
    step -= 2 * std::numbers::pi * std::round(step / (2 * std::numbers::pi));
    unwrapped += step;
    last_angle = pos[0];
    worst_theta = std::max(worst_theta, std::abs(unwrapped - exact / pitch));
    joint.evaluate(q, s.t, g);
    worst_rows = std::max(worst_rows, g.cwiseAbs().maxCoeff());
  }
};

// The scheme is second order: the error against the closed form falls by 4
// when the step halves (measured: 8.2e-6, 2.1e-6, 5.1e-7 m at dt = 2, 1,
// 0.5 ms over a descent of 0.098 m), while energy and rows stay exact.
TEST(ScrewJoint, NutOnAVerticalScrewFollowsTheClosedForm) {
  const Model model = load_yaml_model(std::string(HAMILTON_MODELS_DIR) + "/screw_jack.yaml");
  const double m = 2.0, I = 0.01, p = 0.005, g = 9.81;  // the model's values
  const double a = -g * m * p * p / (m * p * p + I);
  double error[2] = {0.0, 0.0};
  for (int k = 0; k < 2; ++k) {
    Track track;
    track.pitch = p;
    track.a = a;
    HamiltonScheme scheme(model.system, HamiltonOptions{});
    RunOptions o;
    o.dt = model.simulation.dt / double(1 << k);
    o.duration = model.simulation.duration;
    o.energy_scale = model.simulation.energy_scale;
    const RunSummary r = simulate(model.system, scheme, model.initial.state, o, &track);
    ASSERT_TRUE(r.completed) << (r.failure ? r.failure->reason : "");
    const double d_end = 0.5 * a * o.duration * o.duration;
    std::printf(
        "[ measured ] screw jack, dt %.4g s: d(2 s) = %.6f m (%.2f turns), max |d - a t^2/2| "
        "%.2e m, max |theta - d/p| %.2e rad, rows %.2e, max |dE|/E_s %.2e\n",
        o.dt, d_end, std::abs(d_end / p) / (2 * std::numbers::pi), track.worst_d, track.worst_theta,
        track.worst_rows, r.energy.max_abs);
    EXPECT_GT(std::abs(d_end / p), 6 * std::numbers::pi);  // three turns and more
    EXPECT_LT(track.worst_d, 5e-5 * std::abs(d_end));
    EXPECT_LT(track.worst_theta, 5e-5 * std::abs(d_end / p));
    EXPECT_LT(track.worst_rows, 1e-13);
    EXPECT_LT(r.energy.max_abs, 1e-12);
    error[k] = track.worst_d;
  }
  EXPECT_NEAR(error[0] / error[1], 4.0, 0.4);  // second order
}

TEST(ScrewJoint, ZeroPitchIsRefusedAtItsLine) {
  const std::string text =
      "bodies:\n"
      "  - {name: nut, type: rigid_body, mass: 1, inertia: {ixx: 1, iyy: 1, izz: 1}, position: "
      "[0, 0, 0]}\n"
      "joints:\n"
      "  - {name: thread, type: screw, bodies: [world, nut], pitch: 0}\n";
  try {
    load_yaml_model_from_string(text, "screw.yaml");
    ADD_FAILURE() << "accepted";
  } catch (const ModelError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("screw.yaml:4:"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("pitch must be finite and non-zero"));
  }
}

}  // namespace
}  // namespace hamilton
