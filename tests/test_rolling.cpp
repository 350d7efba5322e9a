// A sphere rolling on a plane (docs/theory.md, rolling): its contact point
// moves over the body, so sticking friction is the non-holonomic slip map
// s = W(qm) dq = 0 (joints/plane_contact.hpp). Checked against the closed
// forms of rolling (v = omega r; down an incline at 5/7 g sin a) and of
// sliding while friction's torque spins the sphere up, and the step's
// Newton matrix against finite differences.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "hamilton/hamilton_scheme.hpp"
#include "model/yaml_loader.hpp"
#include "support/contact_run.hpp"
#include "support/contact_step_jacobian.hpp"
#include "support/model_texts.hpp"

namespace hamilton {
namespace {

constexpr double kG = 9.81;  // m/s^2
constexpr double kPi = 3.14159265358979323846;

using testing::yaml_vector;

// A solid sphere (m = 1.5 kg, r = 0.1 m, J = 2/5 m r^2) touching a plane
// through the origin that rises at `angle` along +x, with Coulomb's mu;
// velocity and spin in the world.
struct Sphere {
  double angle = 0.0, mu = 0.5;
  Vector3 velocity = Vector3::Zero(), spin = Vector3::Zero();
  bool gravity = true;
  double m = 1.5, r = 0.1;
  Vector3 up() const { return {std::cos(angle), 0.0, std::sin(angle)}; }
  Vector3 normal() const { return {-std::sin(angle), 0.0, std::cos(angle)}; }
  Vector3 centre() const { return r * normal(); }
  double inertia() const { return 0.4 * m * r * r; }
  std::string text() const {
    char b[512];
    std::snprintf(b, sizeof b,
                  "bodies:\n  - {name: ball, type: rigid_body, mass: %.17g, inertia: {ixx: %.17g, "
                  "iyy: %.17g, izz: %.17g},\n     position: %s, velocity: %s, angular_velocity: "
                  "%s}\njoints:\n  - {name: plane, type: plane_contact, body: ball, radius: %.17g, "
                  "normal: %s, friction: %.17g}\n",
                  m, inertia(), inertia(), inertia(), yaml_vector(centre()).c_str(),
                  yaml_vector(velocity).c_str(), yaml_vector(spin).c_str(), r,
                  yaml_vector(normal()).c_str(), mu);
    std::string t = b;
    if (gravity) t += "effects:\n  - {type: gravity, acceleration: [0, 0, -9.81]}\n";
    return t;
  }
};

// The world angular velocity of a rigid body from its directors' rates:
// dd_k/dt = w x d_k, so w = 1/2 sum_k d_k x dd_k/dt.
Vector3 angular_velocity(const State& s) {
  Vector3 w = Vector3::Zero();
  for (int k = 0; k < 3; ++k)
    w += 0.5 * Vector3(s.q.segment<3>(3 + 3 * k)).cross(Vector3(s.v.segment<3>(3 + 3 * k)));
  return w;
}

// Rolling on a level plane at v = omega r: no force acts along the plane,
// so it keeps rolling, and no work is done (the slip is zero at every step):
// the energy is exact. The discrete no-slip condition is r sin(dtheta) per
// step where rolling is r dtheta, and the directors' rates carry the step's
// O(h^2) too: v = omega r holds to (omega h)^2 / 2, at second order.
TEST(Rolling, SphereRollsOnALevelPlaneWithVEqualOmegaR) {
  Sphere s;
  s.velocity = {1.2, 0.0, 0.0};
  s.spin = {0.0, 1.2 / s.r, 0.0};  // v = omega x (r n)
  const Model model = load_yaml_model_from_string(s.text(), "roll.yaml");
  const double T = 0.5, omega = 1.2 / s.r;
  double mismatch[2];
  for (int k = 0; k < 2; ++k) {
    const double h = k == 0 ? 1e-3 : 5e-4, bound = 0.5 * (omega * h) * (omega * h);
    const testing::ContactRun r = testing::run(model, T, h);
    ASSERT_TRUE(r.summary.completed);
    mismatch[k] = r.end.v[0] - angular_velocity(r.end).y() * s.r;
    std::printf("[ measured ] rolling level, h %g: v - omega r %.2e m/s, max |dE| %.1e J\n", h,
                mismatch[k], r.max_energy_change);
    EXPECT_LT(std::abs(mismatch[k]), bound * 1.2) << "h = " << h;
    EXPECT_NEAR(r.end.v[0], 1.2, bound * 1.2) << "h = " << h;
    EXPECT_NEAR(r.end.q[0], 1.2 * T, bound * 1.2 * T) << "h = " << h;
    EXPECT_LT(r.max_energy_change, 1e-12) << "h = " << h;
    EXPECT_LT(std::abs(r.summary.contacts->friction_work), 1e-12) << "h = " << h;
    EXPECT_EQ(r.summary.contacts->slides, 0) << "h = " << h;
  }
  EXPECT_GT(mismatch[0] / mismatch[1], 3.5);  // second order
}

// Released on an incline with enough friction (mu >= 2/7 tan a) it rolls
// down at 5/7 g sin a, the friction force 2/7 m g sin a inside its cone;
// rolling does no work, so the energy (kinetic + potential) stays exact.
TEST(Rolling, SphereRollsDownAnInclineAtFiveSeventhsGSinA) {
  Sphere s;
  s.angle = 30.0 * kPi / 180.0;
  s.mu = 0.4;
  const Model model = load_yaml_model_from_string(s.text(), "incline.yaml");
  const double T = 0.5, h = 1e-3;
  const testing::ContactRun r = testing::run(model, T, h);
  ASSERT_TRUE(r.summary.completed);
  const double a = 5.0 / 7.0 * kG * std::sin(s.angle);
  const Vector3 x = r.end.q.head<3>() - s.centre();
  const double omega = a * T / s.r, bound = (omega * h) * (omega * h) / 6;  // the largest
  std::printf("[ measured ] rolling down 30 deg: distance error %.2e relative, max |dE| %.1e J\n",
              (x.dot(s.up()) + 0.5 * a * T * T) / (0.5 * a * T * T), r.max_energy_change);
  EXPECT_NEAR(x.dot(s.up()), -0.5 * a * T * T, 2 * bound * 0.5 * a * T * T);
  EXPECT_NEAR(r.end.v.head<3>().dot(s.up()), -a * T, 2 * bound * a * T);
  EXPECT_NEAR(x.dot(s.normal()), 0.0, 1e-13);
  EXPECT_NEAR(angular_velocity(r.end).y() * s.r, r.end.v.head<3>().dot(s.up()), 2 * bound * a * T);
  EXPECT_LT(r.max_energy_change, 1e-12);
  EXPECT_EQ(r.summary.contacts->slides, 0);
}

// models/rolling_sphere.yaml as shipped: the same law over its 1 s.
TEST(Rolling, ShippedRollingSphereRollsAtFiveSeventhsGSinA) {
  const Model model = load_yaml_model(std::string(HAMILTON_MODELS_DIR) + "/rolling_sphere.yaml");
  const double T = 1.0, h = 1e-3, angle = 30.0 * kPi / 180.0;
  const testing::ContactRun r = testing::run(model, T, h);
  ASSERT_TRUE(r.summary.completed);
  const double a = 5.0 / 7.0 * kG * std::sin(angle);
  const double omega = a * T / 0.1, bound = (omega * h) * (omega * h) / 6;
  const Vector3 up{std::cos(angle), 0.0, std::sin(angle)};
  const Vector3 x = r.end.q.head<3>() - model.initial.state.q.head<3>();
  EXPECT_NEAR(x.dot(up), -0.5 * a * T * T, 2 * bound * 0.5 * a * T * T);
  EXPECT_LT(r.max_energy_change, 1e-12);
  EXPECT_EQ(r.summary.contacts->slides, 0);
}

// mu < 2/7 tan a: it slides, the centre accelerating at g (sin a - mu cos a)
// (exact: constant forces), while friction's torque about the centre,
// mu m g cos a times r, spins it up at 5/2 mu g cos a / r (exact too). The
// energy never rises at a step and what it loses is friction's work.
TEST(Rolling, SphereSlidingDownASteepInclineSpinsUpByFrictionsTorque) {
  Sphere s;
  s.angle = 40.0 * kPi / 180.0;
  s.mu = 0.1;
  const Model model = load_yaml_model_from_string(s.text(), "slide.yaml");
  const double T = 0.4;
  const testing::ContactRun r = testing::run(model, T, 1e-3);
  ASSERT_TRUE(r.summary.completed);
  const double c = std::cos(s.angle), a = kG * (std::sin(s.angle) - s.mu * c);
  const double alpha = 2.5 * s.mu * kG * c / s.r;
  const Vector3 x = r.end.q.head<3>() - s.centre();
  std::printf(
      "[ measured ] sphere sliding: position error %.1e m, spin error %.1e relative, "
      "largest rise %.1e J\n",
      x.dot(s.up()) + 0.5 * a * T * T, (angular_velocity(r.end).y() + alpha * T) / (alpha * T),
      r.largest_rise);
  EXPECT_NEAR(x.dot(s.up()), -0.5 * a * T * T, 1e-9);
  EXPECT_NEAR(r.end.v.head<3>().dot(s.up()), -a * T, 1e-8);
  // The spin-up is the directors' rotation under a constant torque: the
  // step's O(h^2), (omega h)^2 / 6 relative at the end.
  const double omega = alpha * T, bound = (omega * 1e-3) * (omega * 1e-3) / 6;
  EXPECT_NEAR(angular_velocity(r.end).y(), -omega, bound * omega);
  EXPECT_LE(r.largest_rise, 1e-12);
  EXPECT_NEAR(-r.final_energy_change, r.summary.contacts->friction_work, 1e-12);
  // What friction took: mu N times the slip, the centre's path less the
  // rolled one: integral of (a - alpha r) t dt.
  const double slip = 0.5 * (a - alpha * s.r) * T * T;
  const double work = s.mu * s.m * kG * c * slip;
  EXPECT_NEAR(r.summary.contacts->friction_work, work, bound * work);
}

// The rolling step's Newton matrix against central differences of its
// residual, sticking and sliding, a sphere spinning about a tilted axis on
// a tilted plane (both tangents and every director entry involved).
TEST(Rolling, StepJacobianMatchesFiniteDifferencesWhileRollingAndSliding) {
  const Model model = load_yaml_model_from_string(
      "bodies:\n  - {name: b, type: rigid_body, mass: 1.5, inertia: {ixx: 0.006, iyy: 0.006, "
      "izz: 0.006},\n     position: [0.2, 0.1, 0.5], orientation: {rpy: [0.5, 0.2, -0.4]}, "
      "velocity: [0.3, -0.7, 0.1], angular_velocity: [1, -2, 0.5]}\n"
      "joints:\n  - {name: c, type: plane_contact, body: b, point: [0.01, -0.02, 0.03], radius: "
      "0.1, friction: 0.4,\n     plane_point: [0, 0, -0.2], normal: [0.1, -0.3, 1]}\n"
      "effects:\n  - {type: gravity, acceleration: [0, 0, -9.81]}\n",
      "rolling.yaml");
  std::mt19937 rng(11);
  for (UnilateralMode mode : {UnilateralMode::Held, UnilateralMode::Sliding})
    EXPECT_LT(testing::contact_step_jacobian_error(model, mode, rng), 1e-6)
        << (mode == UnilateralMode::Held ? "rolling" : "sliding");
}

}  // namespace
}  // namespace hamilton
