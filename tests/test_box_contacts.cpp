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
#include <utility>
#include <vector>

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
// `tilt` (rad) turns it about its bottom edge at +a (corners 0 and 2), which
// stays on the plane, lifting the edge at -a; `com` (body frame) moves the
// centre of mass off the box's centre.
struct Box {
  double angle = 0.0, mu = 0.0, lift = 0.0, tilt = 0.0;
  Vector3 velocity = Vector3::Zero(), spin = Vector3::Zero();  // world, m/s and rad/s
  Vector3 com = Vector3::Zero();
  double m = 2.0, a = 0.2, b = 0.1, c = 0.05;
  Vector3 up() const { return {std::cos(angle), 0.0, std::sin(angle)}; }
  Vector3 normal() const { return {-std::sin(angle), 0.0, std::cos(angle)}; }
  Vector3 centre() const {
    return (a - a * std::cos(tilt) + c * std::sin(tilt)) * up() +
           (a * std::sin(tilt) + c * std::cos(tilt) + lift) * normal();
  }
  Vector3 corner(int k) const { return {k & 1 ? -a : a, k & 2 ? -b : b, -c}; }
  std::string text() const {
    const double ixx = m * (b * b + c * c) / 3, iyy = m * (a * a + c * c) / 3,
                 izz = m * (a * a + b * b) / 3;
    char inertia[160];
    std::snprintf(inertia, sizeof inertia, "{ixx: %.17g, iyy: %.17g, izz: %.17g}", ixx, iyy, izz);
    std::string t = "bodies:\n  - {name: box, type: rigid_body, mass: " + std::to_string(m) +
                    ", inertia: " + inertia + ", centre_of_mass: " + yaml_vector(com) +
                    ",\n     position: " + yaml_vector(centre()) +
                    ", orientation: {rpy: " + yaml_vector({0.0, tilt - angle, 0.0}) +
                    "},\n     velocity: " + yaml_vector(velocity) +
                    ", angular_velocity: " + yaml_vector(spin) + "}\njoints:\n";
    for (int k = 0; k < 4; ++k) {
      t += "  - {name: corner" + std::to_string(k) +
           ", type: plane_contact, body: box, point: " + yaml_vector(corner(k)) +
           ", normal: " + yaml_vector(normal()) +
           (mu > 0 ? ", friction: " + std::to_string(mu) : std::string()) + "}\n";
    }
    return t + "effects:\n  - {type: gravity, acceleration: [0, 0, -9.81]}\n";
  }
};

struct BoxRun {
  testing::ContactRun r;
  Vector gaps;    // m, every corner's at the end
  Vector forces;  // N, every corner's normal force at the end (-lambda; 0 if implied)
  std::vector<UnilateralMode> modes;  // every corner's gap row at the end
  double normal = 0.0;                // N, the corners' total normal force at the end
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

// Per step from `from` (s) on: the largest |gap| of a gap row, the largest
// |v| and the largest move of one step |q2 - q1|, for a box that must be at
// rest on its face.
struct Settled final : Observer {
  const System* system = nullptr;
  Observer* next = nullptr;
  double from = 0.0, worst_gap = 0.0, fastest = 0.0, moved = 0.0;
  Vector last;
  void on_start(const System& s, const State& x) override {
    system = &s;
    if (next) next->on_start(s, x);
  }
  void on_step(const State& x, const Sample& sample, const MetricsAccumulator& m) override {
    if (next) next->on_step(x, sample, m);
    if (x.t < from) return;
    Vector gaps(system->unilateral_row_count());
    system->gaps(x.q, x.t, gaps);
    const int rows = static_cast<int>(gaps.size()) / 4;  // 1 per corner, 3 with friction
    for (int k = 0; k < 4; ++k) worst_gap = std::max(worst_gap, std::abs(gaps[rows * k]));
    fastest = std::max(fastest, x.v.norm());
    if (last.size() != 0) moved = std::max(moved, (x.q - last).norm());
    last = x.q;
  }
};

BoxRun run(const Box& box, double duration, double dt, Settled* settled = nullptr) {
  const Model model = load_yaml_model_from_string(box.text(), "box.yaml");
  auto scheme = make_scheme(model.system, SchemeSpec{});
  RunOptions o;
  o.dt = dt;
  o.duration = duration;
  Balance balance;
  testing::EnergyTrack energy;
  energy.next = &balance;
  if (settled) {
    settled->next = energy.next;
    energy.next = settled;
  }
  BoxRun b;
  b.r.summary = simulate(model.system, *scheme, model.initial.state, o, &energy);
  b.r.largest_rise = energy.largest_rise;
  b.r.final_energy_change = energy.last - energy.initial;
  b.r.end = scheme->state();
  b.worst_balance = balance.worst;
  const auto& contact = dynamic_cast<const ContactScheme&>(*scheme);
  b.r.events = contact.contacts()->events;
  b.gaps.resize(model.system.unilateral_row_count());
  model.system.gaps(b.r.end.q, b.r.end.t, b.gaps);
  const Vector& lambda = contact.step().unilateral_lambda();
  const int rows = box.mu > 0 ? 3 : 1;
  Vector gaps(4);
  b.forces.resize(4);
  for (int k = 0; k < 4; ++k) {
    gaps[k] = b.gaps[rows * k];
    b.forces[k] = -lambda[rows * k];  // the contact force is -lambda
    b.modes.push_back(contact.step().unilateral_mode(rows * k));
    b.normal -= lambda[rows * k];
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
  // It ends resting on its face on all four corners: when it stuck, the
  // corner split the row selection chose pulled at one corner, but a split
  // with all four pushing exists (it rests on its face), so none was
  // released. (Releasing by the first split left it balanced on a
  // diagonal, an unstable equilibrium it tipped from by round-off, its
  // gaps growing 1.47x every 50 ms to 1.3e-13 m at 0.8 s.)
  EXPECT_EQ(b.r.summary.contacts->releases, 0);
  for (int c = 0; c < 4; ++c) {
    EXPECT_TRUE(b.modes[c] == UnilateralMode::Active || b.modes[c] == UnilateralMode::Implied)
        << "corner " << c;
    EXPECT_GE(b.forces[c], -1e-9 * box.m * kG) << "corner " << c;
  }
  std::printf("[ measured ] spinning box: end gaps %.1e m, corner forces [%.4f %.4f %.4f %.4f] N\n",
              b.gaps.cwiseAbs().maxCoeff(), b.forces[0], b.forces[1], b.forces[2], b.forces[3]);
  EXPECT_LT(b.gaps.cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_NEAR(b.r.summary.contacts->friction_work, kinetic, 1e-9 * kinetic);
}

// Placed at rest on its face: four corners on three normal degrees of
// freedom, the corner forces indeterminate. The centred box is the critical
// case: the three corners the step solves for give the one across from the
// fourth zero force (the centre lies on the diagonal of the other two), which
// round-off makes pull. Statics says the face carries the box with every
// corner pushing (m g / 4 each is one such split), so no corner is released:
// the box stays at rest on all four, gaps at round-off however long it
// stands, every corner force >= 0, their sum m g and their moment about the
// centre of mass zero. With the centre of mass off the centre (towards
// corner 3), the first three corners' own split pulls at corner 0 (-m g/2
// (dx/a + dy/b) > 0) while the four can still push: the same.
TEST(BoxContacts, BoxAtRestOnItsFaceStaysThereOnAllFourCorners) {
  struct Case {
    double mu;
    Vector3 com;
  };
  for (const Case& k : {Case{0.0, Vector3::Zero()}, Case{0.5, Vector3::Zero()},
                        Case{0.0, Vector3(-0.05, -0.03, 0.0)}}) {
    SCOPED_TRACE("mu = " + std::to_string(k.mu) + ", centre of mass " +
                 testing::yaml_vector(k.com));
    Box box;
    box.mu = k.mu;
    box.com = k.com;
    Settled settled;
    const double T = 4.0;
    const BoxRun b = run(box, T, 1e-3, &settled);
    ASSERT_TRUE(b.r.summary.completed);
    const double W = box.m * kG;
    // The corners' moment about the centre of mass, in the plane.
    Eigen::Vector2d moment = Eigen::Vector2d::Zero();
    for (int c = 0; c < 4; ++c) moment += b.forces[c] * (box.corner(c) - box.com).head<2>();
    std::printf(
        "[ measured ] box at rest on its face, mu %g, centre of mass (%g, %g): %g s, max |gap| "
        "%.1e m, max |v| %.1e, %ld releases, forces [%.4f %.4f %.4f %.4f] N, moment %.1e N m\n",
        k.mu, k.com[0], k.com[1], T, settled.worst_gap, settled.fastest,
        b.r.summary.contacts->releases, b.forces[0], b.forces[1], b.forces[2], b.forces[3],
        moment.norm());
    EXPECT_EQ(b.r.summary.contacts->releases, 0);
    EXPECT_EQ(b.r.summary.contacts->impacts, 0);
    for (int c = 0; c < 4; ++c) {
      EXPECT_TRUE(b.modes[c] == UnilateralMode::Active || b.modes[c] == UnilateralMode::Implied)
          << "corner " << c << " left the active set";
      EXPECT_GE(b.forces[c], -1e-9 * W) << "corner " << c << " pulls";
    }
    EXPECT_LT(settled.worst_gap, 1e-15);  // m, at every step end
    EXPECT_LT(settled.fastest, 1e-11);
    EXPECT_NEAR(b.normal, W, 1e-9 * W);
    EXPECT_LT(moment.norm(), 1e-9 * W * box.a);
    EXPECT_LE(b.r.largest_rise, 1e-14);
  }
}

// The closed-form motion of a box rocking about one bottom edge, its
// angle th (the face's tilt) falling from th0 = 0.3 rad to 0 under
// gravity, the centre of mass at height h(th) = a sin th + c cos th above
// the edge: sticking on the edge (mu 2), I_e th'' = -m g h'(th) with I_e =
// I_c + m (a^2 + c^2) about the edge; frictionless, the centre of mass
// falls straight down (no horizontal force) and (m h'^2 + I_c) th'' + m h'
// h'' th'^2 = -m g h'. Integrated here by RK4 at 1e-5 s (an independent
// method) to the time th reaches 0; the angular rate there is the energy's,
// sqrt(2 m g (h(th0) - c) / J) with J = I_e or m a^2 + I_c.
struct Rocking {
  double m, a, c, ic;  // kg, m, m, kg m^2 (about the centre of mass, about y)
  bool sticking;
  double h1(double th) const { return a * std::cos(th) - c * std::sin(th); }
  double h2(double th) const { return -a * std::sin(th) - c * std::cos(th); }
  double accel(double th, double w) const {
    if (sticking) return -m * kG * h1(th) / (ic + m * (a * a + c * c));
    return -(m * kG * h1(th) + m * h1(th) * h2(th) * w * w) / (m * h1(th) * h1(th) + ic);
  }
  // The time th falls from th0 to 0, and th' there (< 0).
  std::pair<double, double> landing(double th0) const {
    double t = 0.0, th = th0, w = 0.0;
    const double dt = 1e-5;
    for (;;) {
      const double k1t = w, k1w = accel(th, w);
      const double k2t = w + 0.5 * dt * k1w, k2w = accel(th + 0.5 * dt * k1t, k2t);
      const double k3t = w + 0.5 * dt * k2w, k3w = accel(th + 0.5 * dt * k2t, k3t);
      const double k4t = w + dt * k3w, k4w = accel(th + dt * k3t, k4t);
      const double th_next = th + dt / 6 * (k1t + 2 * k2t + 2 * k3t + k4t);
      const double w_next = w + dt / 6 * (k1w + 2 * k2w + 2 * k3w + k4w);
      if (th_next <= 0.0) {  // the last piece at the rate there (th'' changes little in it)
        const double s = th / (th - th_next);
        return {t + s * dt, w + s * (w_next - w)};
      }
      t += dt;
      th = th_next;
      w = w_next;
    }
  }
};

// Tipped 0.3 rad on its edge and let go, the box falls back onto its face:
// the other two corners land together at the closed form's time and speed
// (2 a |th'|), the plastic impact takes the whole kinetic energy m g (h(th0)
// - c), and then it rests on all four corners, gaps at round-off.
TEST(BoxContacts, BoxTippedOnAnEdgeFallsBackAsTheClosedFormSays) {
  for (const double mu : {2.0, 0.0}) {
    SCOPED_TRACE("mu = " + std::to_string(mu));
    Box box;
    box.mu = mu;
    box.tilt = 0.3;
    const Rocking rocking{box.m, box.a, box.c, box.m * (box.a * box.a + box.c * box.c) / 3, mu > 0};
    const auto [t_land, w_land] = rocking.landing(box.tilt);
    const double drop =
        box.m * kG * (box.a * std::sin(box.tilt) + box.c * std::cos(box.tilt) - box.c);  // J
    const double J = mu > 0 ? rocking.ic + box.m * (box.a * box.a + box.c * box.c)
                            : box.m * box.a * box.a + rocking.ic;
    ASSERT_NEAR(w_land, -std::sqrt(2 * drop / J), 1e-9);  // the RK4 against the energy
    Settled settled;
    settled.from = t_land + 0.01;
    const BoxRun b = run(box, 1.0, 1e-3, &settled);
    ASSERT_TRUE(b.r.summary.completed)
        << (b.r.summary.failure ? b.r.summary.failure->reason : std::string());
    ASSERT_GE(b.r.events.size(), 1u);
    const ImpactEvent& first = b.r.events.front();
    std::printf(
        "[ measured ] box tipped on an edge, mu %g: lands at %.9f s (closed form %.9f), at %.9f "
        "m/s (%.9f), %zu impacts, impact loss - m g dh %.1e J, then max |gap| %.1e m, max |v| "
        "%.1e, max step %.1e m, %ld releases\n",
        mu, first.time, t_land, first.approach_speed, -2 * box.a * w_land, b.r.events.size(),
        b.r.summary.contacts->impact_loss - drop, settled.worst_gap, settled.fastest, settled.moved,
        b.r.summary.contacts->releases);
    if (mu > 0) {
      EXPECT_EQ(b.r.summary.contacts->slides, 0);  // the edge held
    }
    // The step's O(h^2) on a motion with rates of 10 rad/s.
    EXPECT_NEAR(first.time, t_land, 1e-5);
    EXPECT_NEAR(first.approach_speed, -2 * box.a * w_land, 1e-5);
    for (const ImpactEvent& e : b.r.events) EXPECT_NEAR(e.time, first.time, 1e-12);
    EXPECT_NEAR(b.r.summary.contacts->impact_loss, drop, 1e-9 * drop);
    EXPECT_LE(b.r.largest_rise, 1e-12);
    EXPECT_LT(b.worst_balance, 1e-12);
    // At rest on its face from then on, on all four corners: no step moves
    // it. Its velocity keeps the endpoint step's O(h^2) defect off the held
    // rows' velocity space from the swing (the impact law carries it
    // through; docs/theory.md), mirrored at every step with no motion, and
    // the corner forces alternate with it about m g.
    EXPECT_EQ(b.r.summary.contacts->releases, 0);
    for (int c = 0; c < 4; ++c)
      EXPECT_TRUE(b.modes[c] == UnilateralMode::Active || b.modes[c] == UnilateralMode::Implied)
          << "corner " << c;
    EXPECT_LT(settled.worst_gap, 1e-15);
    EXPECT_LT(settled.moved, 1e-15);
    EXPECT_LT(settled.fastest, 1e-4);
  }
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
