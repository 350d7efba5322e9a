// Several contacts on one rigid body (docs/theory.md, dependent contact
// rows): a box on its four bottom corners, whose rows are linearly
// dependent (four gaps on three normal degrees of freedom, eight sticking
// tangents on three in-plane ones). The step solves for an independent set
// and holds the rest by dependency; the tests check what that must give
// whatever set is picked: rest at round-off on every corner with the total
// normal force m g, the closed forms of sliding and sticking on an incline,
// and friction's torque about the centre doing no more than take energy.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "hamilton/contact_scheme.hpp"
#include "hamilton/simulator.hpp"
#include "model/yaml_loader.hpp"
#include "schemes/scheme_factory.hpp"
#include "support/contact_run.hpp"
#include "support/model_texts.hpp"

namespace hamilton {
namespace {

constexpr double kG = 9.81;  // m/s^2
constexpr double kPi = 3.14159265358979323846;

using testing::yaml_vector;

// A 2 kg box, half extents a x b x c, on a plane through the origin rising
// at `angle` along +x, its bottom face's centre `lift` above the plane, the
// four bottom corners plane contacts with Coulomb's mu (0: frictionless).
struct Box {
  double angle = 0.0, mu = 0.0, lift = 0.0;
  Vector3 velocity = Vector3::Zero(), spin = Vector3::Zero();  // world, m/s and rad/s
  double m = 2.0, a = 0.2, b = 0.1, c = 0.05;
  Vector3 up() const { return {std::cos(angle), 0.0, std::sin(angle)}; }
  Vector3 normal() const { return {-std::sin(angle), 0.0, std::cos(angle)}; }
  Vector3 centre() const { return (c + lift) * normal(); }
  std::string text() const {
    const double ixx = m * (b * b + c * c) / 3, iyy = m * (a * a + c * c) / 3,
                 izz = m * (a * a + b * b) / 3;
    char inertia[160];
    std::snprintf(inertia, sizeof inertia, "{ixx: %.17g, iyy: %.17g, izz: %.17g}", ixx, iyy, izz);
    std::string t = "bodies:\n  - {name: box, type: rigid_body, mass: " + std::to_string(m) +
                    ", inertia: " + inertia + ",\n     position: " + yaml_vector(centre()) +
                    ", orientation: {rpy: " + yaml_vector({0.0, -angle, 0.0}) +
                    "},\n     velocity: " + yaml_vector(velocity) +
                    ", angular_velocity: " + yaml_vector(spin) + "}\njoints:\n";
    for (int k = 0; k < 4; ++k) {
      const Vector3 corner{k & 1 ? -a : a, k & 2 ? -b : b, -c};
      t += "  - {name: corner" + std::to_string(k) +
           ", type: plane_contact, body: box, point: " + yaml_vector(corner) +
           ", normal: " + yaml_vector(normal()) +
           (mu > 0 ? ", friction: " + std::to_string(mu) : std::string()) + "}\n";
    }
    return t + "effects:\n  - {type: gravity, acceleration: [0, 0, -9.81]}\n";
  }
};

struct BoxRun {
  testing::ContactRun r;
  Vector gaps;          // m, every corner's at the end
  double normal = 0.0;  // N, the corners' total normal force at the end
  Eigen::Vector2d tangential =
      Eigen::Vector2d::Zero();  // N, their total tangential force (t_1, t_2 of the plane)
  double worst_balance = 0.0;   // J, max |E - E0 + dissipated - supplied| over the steps
};

// Per step: the energy account's balance.
struct Balance final : Observer {
  const System* system = nullptr;
  double E0 = 0.0, worst = 0.0;
  void on_start(const System& s, const State& x) override {
    system = &s;
    E0 = s.energy(x.q, x.v);
  }
  void on_step(const State& x, const Sample& sample, const MetricsAccumulator&) override {
    worst = std::max(worst,
                     std::abs(system->energy(x.q, x.v) - E0 + sample.dissipated - sample.supplied));
  }
};

BoxRun run(const Box& box, double duration, double dt) {
  const Model model = load_yaml_model_from_string(box.text(), "box.yaml");
  auto scheme = make_scheme(model.system, SchemeSpec{});
  RunOptions o;
  o.dt = dt;
  o.duration = duration;
  Balance balance;
  testing::EnergyTrack energy;
  energy.next = &balance;
  BoxRun b;
  b.r.summary = simulate(model.system, *scheme, model.initial.state, o, &energy);
  b.r.largest_rise = energy.largest_rise;
  b.r.final_energy_change = energy.last - energy.initial;
  b.r.end = scheme->state();
  b.worst_balance = balance.worst;
  const auto& contact = dynamic_cast<const ContactScheme&>(*scheme);
  b.gaps.resize(model.system.unilateral_row_count());
  model.system.gaps(b.r.end.q, b.r.end.t, b.gaps);
  const Vector& lambda = contact.step().unilateral_lambda();
  const int rows = box.mu > 0 ? 3 : 1;
  Vector gaps(4);
  for (int k = 0; k < 4; ++k) {
    gaps[k] = b.gaps[rows * k];
    b.normal -= lambda[rows * k];  // the contact force is -lambda
    if (rows == 3) b.tangential -= lambda.segment<2>(rows * k + 1);
  }
  b.gaps = gaps;
  return b;
}

// Dropped flat from 5 cm, plastic (e = 0): the four corners hit at once,
// the impulses (one corner at a time) stop the box, and it rests on all
// four with gap 0 at each to round-off, carried by the total normal force
// m g however the indeterminate share between the corners falls.
TEST(BoxContacts, BoxDroppedFlatRestsOnAllFourCorners) {
  for (double mu : {0.0, 0.5}) {
    Box box;
    box.mu = mu;
    box.lift = 0.05;
    const BoxRun b = run(box, 0.3, 1e-3);
    ASSERT_TRUE(b.r.summary.completed) << "mu = " << mu;
    EXPECT_GE(b.r.summary.contacts->impacts, 1) << "mu = " << mu;
    EXPECT_LT(b.gaps.cwiseAbs().maxCoeff(), 1e-13) << "mu = " << mu;
    EXPECT_LT(b.r.end.v.norm(), 1e-12) << "mu = " << mu;
    EXPECT_NEAR(b.normal, box.m * kG, 1e-9 * box.m * kG) << "mu = " << mu;
    EXPECT_LE(b.r.largest_rise, 1e-12) << "mu = " << mu;
    EXPECT_LT(b.worst_balance, 1e-12) << "mu = " << mu;
    std::printf(
        "[ measured ] box dropped flat, mu %g: %ld impacts, max |gap| %.1e m, |v| %.1e, "
        "N - m g %.1e N, balance %.1e J\n",
        mu, b.r.summary.contacts->impacts, b.gaps.cwiseAbs().maxCoeff(), b.r.end.v.norm(),
        b.normal - box.m * kG, b.worst_balance);
    // It fell 5 cm: the impact took m g h, the whole kinetic energy.
    EXPECT_NEAR(b.r.summary.contacts->impact_loss, box.m * kG * box.lift, 1e-9) << "mu = " << mu;
  }
}

// Placed on an incline steeper than friction holds (tan a > mu): the box
// slides without turning at g (sin a - mu cos a), the closed form, to
// round-off (constant forces: the endpoint step integrates them exactly).
// Friction acts at the corners, below the centre: its torque tips the
// normal forces forward, which the dependent rows must carry.
TEST(BoxContacts, BoxSlidesDownAnInclineAtTheClosedFormAcceleration) {
  Box box;
  box.angle = 30.0 * kPi / 180.0;
  box.mu = 0.3;
  const double T = 0.5;
  const BoxRun b = run(box, T, 1e-3);
  ASSERT_TRUE(b.r.summary.completed);
  const double accel = kG * (std::sin(box.angle) - box.mu * std::cos(box.angle));
  const Vector3 x = b.r.end.q.head<3>() - box.centre();
  std::printf(
      "[ measured ] box sliding: position error %.1e m, velocity error %.1e m/s, "
      "largest rise %.1e J, balance %.1e J\n",
      x.dot(box.up()) + 0.5 * accel * T * T, b.r.end.v.head<3>().dot(box.up()) + accel * T,
      b.r.largest_rise, b.worst_balance);
  EXPECT_NEAR(x.dot(box.up()), -0.5 * accel * T * T, 1e-10);
  EXPECT_NEAR(x.dot(box.normal()), 0.0, 1e-13);
  EXPECT_NEAR(b.r.end.v.head<3>().dot(box.up()), -accel * T, 1e-9);
  EXPECT_LT(b.r.end.v.tail<9>().norm(), 1e-9);  // the directors do not turn
  EXPECT_LT(b.gaps.cwiseAbs().maxCoeff(), 1e-13);
  // The multipliers converge with Newton's tolerance: 1e-9 relative.
  EXPECT_NEAR(b.normal, box.m * kG * std::cos(box.angle), 1e-9 * box.m * kG);
  EXPECT_NEAR(b.tangential.norm(), box.mu * b.normal, 1e-9 * box.m * kG);
  // Friction took mu N per metre slid; no step gained energy.
  EXPECT_NEAR(b.r.summary.contacts->friction_work, box.mu * b.normal * 0.5 * accel * T * T, 1e-9);
  EXPECT_LE(b.r.largest_rise, 1e-12);
  EXPECT_LT(b.worst_balance, 1e-12);
}

// tan a < mu: the four corners stick, the box does not move to round-off,
// held by m g sin a along the slope and m g cos a across it.
TEST(BoxContacts, BoxSticksOnAnInclineFrictionHolds) {
  Box box;
  box.angle = 20.0 * kPi / 180.0;
  box.mu = 0.5;
  const BoxRun b = run(box, 0.5, 1e-3);
  ASSERT_TRUE(b.r.summary.completed);
  std::printf("[ measured ] box sticking: moved %.1e m, |v| %.1e\n",
              (b.r.end.q.head<3>() - box.centre()).norm(), b.r.end.v.norm());
  EXPECT_LT((b.r.end.q.head<3>() - box.centre()).norm(), 1e-14);
  EXPECT_LT(b.r.end.v.norm(), 1e-11);
  EXPECT_EQ(b.r.summary.contacts->slides, 0);
  EXPECT_LT(b.gaps.cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_NEAR(b.normal, box.m * kG * std::cos(box.angle), 1e-9 * box.m * kG);
  EXPECT_NEAR(b.tangential.norm(), box.m * kG * std::sin(box.angle), 1e-9 * box.m * kG);
  EXPECT_LT(std::abs(b.r.summary.contacts->friction_work), 1e-13);
}

// Thrown along a level floor with a spin about the vertical: the corners
// slide in different directions, so friction both brakes the box and
// twists it against its spin (forces at lever arms of 0.22 m). No step
// gains energy, the account balances at round-off, and the box ends at
// rest, the friction work being its whole kinetic energy.
TEST(BoxContacts, SpinningBoxOnAFloorLosesItsEnergyToFrictionOnly) {
  Box box;
  box.mu = 0.4;
  box.velocity = {1.0, 0.5, 0.0};
  box.spin = {0.0, 0.0, 6.0};
  const double kinetic = 0.5 * box.m * box.velocity.squaredNorm() +
                         0.5 * box.m * (box.a * box.a + box.b * box.b) / 3 * 36.0;
  const BoxRun b = run(box, 0.8, 1e-3);
  ASSERT_TRUE(b.r.summary.completed)
      << (b.r.summary.failure ? b.r.summary.failure->reason : std::string());
  std::printf(
      "[ measured ] spinning box: largest rise %.1e J, balance %.1e J, |v| %.1e, "
      "friction work - kinetic %.1e J, %ld releases\n",
      b.r.largest_rise, b.worst_balance, b.r.end.v.norm(),
      b.r.summary.contacts->friction_work - kinetic, b.r.summary.contacts->releases);
  EXPECT_LE(b.r.largest_rise, 1e-12);
  EXPECT_LT(b.worst_balance, 1e-12);
  EXPECT_LT(b.r.end.v.norm(), 1e-9);  // at rest
  // Two diagonal corners carry the box at the end; the other two were
  // released when the box stuck (one of them pulled in the basis the row
  // selection chose for the indeterminate corner forces) and are inactive
  // at gap zero. Balanced on a diagonal, the box is an unstable equilibrium:
  // it tips about it from round-off, the two gaps equal and opposite and
  // growing by 1.47x every 50 ms (2e-15 m at 0.35 s, 1.3e-13 m at 0.8 s,
  // the tipping rate about the diagonal), while the falling corner stays
  // within the touch tolerance and approaches far slower than the 1e-9 m/s
  // that makes an impact of it.
  EXPECT_LT(b.gaps.cwiseAbs().maxCoeff(), 5e-13);
  EXPECT_NEAR(b.r.summary.contacts->friction_work, kinetic, 1e-9 * kinetic);
}

// models/box_on_incline.yaml as shipped: thrown up at 3 m/s, it stops at
// the closed-form v0^2 / (2 g (sin a + mu cos a)) within one step's slide
// and rests there; friction took the kinetic energy less the potential
// gained.
TEST(BoxContacts, ShippedBoxOnInclineStopsAtTheClosedFormDistance) {
  const Model model = load_yaml_model(std::string(HAMILTON_MODELS_DIR) + "/box_on_incline.yaml");
  const testing::ContactRun r = testing::run(model, 1.0, 1e-3);
  ASSERT_TRUE(r.summary.completed);
  const double a = 20.0 * kPi / 180.0, mu = 0.5, v0 = 3.0, m = 2.0;
  const double stop = v0 * v0 / (2 * kG * (std::sin(a) + mu * std::cos(a)));
  const Vector3 up{std::cos(a), 0.0, std::sin(a)};
  const Vector3 start = model.initial.state.q.head<3>();
  std::printf("[ measured ] box_on_incline.yaml: stop %.2e m from the closed form, |v| %.1e\n",
              (r.end.q.head<3>() - start).dot(up) - stop, r.end.v.norm());
  EXPECT_NEAR((r.end.q.head<3>() - start).dot(up), stop, 1e-5);
  EXPECT_LT(r.end.v.norm(), 1e-9);
  EXPECT_LT(r.end.v.tail<9>().norm(), 1e-9);  // it never turned
  const double lost = 0.5 * m * v0 * v0 - m * kG * std::sin(a) * stop;
  EXPECT_NEAR(r.summary.contacts->friction_work, lost, 1e-4 * lost);
  EXPECT_LE(r.largest_rise, 1e-12);
}

}  // namespace
}  // namespace hamilton
