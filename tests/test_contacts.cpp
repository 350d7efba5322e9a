// Contacts and joint limits (docs/theory.md, unilateral constraints): the
// bouncing ball against the closed form of free flight and Newton's
// restitution, a pendulum against its stop, the Panda's URDF limits.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "hamilton/contact_scheme.hpp"
#include "hamilton/errors.hpp"
#include "hamilton/impact_law.hpp"
#include "hamilton/simulator.hpp"
#include "joints/joint_coordinates.hpp"
#include "joints/joint_limit.hpp"
#include "model/yaml_loader.hpp"
#include "model/yaml_reader.hpp"
#include "src/saddle_point_system.hpp"
#include "support/contact_run.hpp"
#include "support/start_refusal.hpp"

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
using testing::EnergyTrack;
using testing::run;

// The limited coordinate of `jl` at a state, and its lowest over a run.
double coordinate_at(const JointLimit& jl, const Vector& q_all) {
  Vector q(jl.local_size());
  gather(jl, q_all, q);
  return jl.coordinate(q);
}
struct LowestCoordinate final : Observer {
  explicit LowestCoordinate(const JointLimit& limit) : jl(limit) {}
  const JointLimit& jl;
  double lowest = 1e9;
  void on_step(const State& s, const Sample&, const MetricsAccumulator&) override {
    lowest = std::min(lowest, coordinate_at(jl, s.q));
  }
};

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
  LowestCoordinate track(jl);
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

// A nut on a vertical screw (pitch p = 0.05 m/rad: it sinks p per radian it
// turns) falls under gravity onto its lower stop at -0.5 rad. One degree of
// freedom, T = (m p^2 + I) th'^2 / 2, V = m g p th: a constant angular
// acceleration th'' = -m g p / (m p^2 + I), so it reaches the stop at t* =
// sqrt(2 0.5 / |th''|) with the kinetic energy m g p 0.5 the fall gave,
// which the dead stop (e = 0) takes; then it rests on the stop.
TEST(JointLimits, NutOnAScrewFallsOntoItsStopAtTheClosedFormTime) {
  const std::string text = R"(
bodies:
  - {name: nut, type: rigid_body, mass: 1.0, inertia: {ixx: 0.02, iyy: 0.02, izz: 0.01},
     position: [0, 0, 0]}
joints:
  - {name: screw, type: screw, bodies: [world, nut], pitch: 0.05, limits: [-0.5, 0.5]}
effects:
  - {type: gravity, acceleration: [0, 0, -9.81]}
)";
  const Model model = load_yaml_model_from_string(text, "screw_stop.yaml");
  const auto& jl = dynamic_cast<const JointLimit&>(*model.system.find_constraint("screw.limits"));
  LowestCoordinate track(jl);
  const ContactRun r = run(model, 0.5, 1e-3, &track);
  ASSERT_TRUE(r.summary.completed);
  ASSERT_EQ(r.events.size(), 1u);
  const double m = 1.0, I = 0.01, p = 0.05, g = 9.81;
  const double accel = m * g * p / (m * p * p + I);  // rad/s^2
  const ImpactEvent& hit = r.events.front();
  std::printf(
      "[ measured ] nut on a screw: stop at %.9f s (closed form %.9f), kinetic %.12f J "
      "(%.12f), lowest angle %+.1e rad past the stop\n",
      hit.time, std::sqrt(1.0 / accel), hit.kinetic_before, m * g * p * 0.5, -0.5 - track.lowest);
  EXPECT_NEAR(hit.time, std::sqrt(1.0 / accel), 1e-6);
  EXPECT_NEAR(hit.kinetic_before, m * g * p * 0.5, 1e-9);  // the discrete energy is exact
  EXPECT_NEAR(hit.kinetic_after, 0.0, 1e-12);
  EXPECT_GE(track.lowest, -0.5 - 1e-12);
  EXPECT_NEAR(coordinate_at(jl, r.end.q), -0.5, 1e-12);  // resting on the stop
}

// A sleeve spinning at w0 = 3 rad/s on a vertical cylindrical joint (its
// axis through the centre of mass, a principal axis) falls under gravity
// onto the displacement's lower stop at -0.3 m. The two coordinates
// decouple: free fall reaches the stop at t* = sqrt(2 0.3 / g) with the
// axial kinetic energy m g 0.3, which the dead stop (e = 0) takes; the
// spin's I w0^2 / 2 is kept through the impact, and the sleeve then rests
// on the stop, still turning.
TEST(JointLimits, SpinningSleeveFallsOntoItsCylindricalStopAndKeepsItsSpin) {
  const std::string text = R"(
bodies:
  - {name: sleeve, type: rigid_body, mass: 2.0, inertia: {ixx: 0.08, iyy: 0.08, izz: 0.1},
     position: [0, 0, 0], angular_velocity: [0, 0, 3.0]}
joints:
  - {name: slide, type: cylindrical, bodies: [world, sleeve], anchor: [0, 0, 0], axis: [0, 0, 1]}
  - {name: slide_stops, type: joint_limit, joint: slide, coordinate: displacement, lower: -0.3,
     upper: 0.3}
effects:
  - {type: gravity, acceleration: [0, 0, -9.81]}
)";
  const Model model = load_yaml_model_from_string(text, "sleeve_stop.yaml");
  const auto& jl = dynamic_cast<const JointLimit&>(*model.system.find_constraint("slide_stops"));
  LowestCoordinate track(jl);
  const ContactRun r = run(model, 0.5, 1e-3, &track);
  ASSERT_TRUE(r.summary.completed);
  ASSERT_EQ(r.events.size(), 1u);
  const double m = 2.0, I = 0.1, w0 = 3.0, g = 9.81, d = 0.3;
  const double spin = 0.5 * I * w0 * w0;  // J
  const ImpactEvent& hit = r.events.front();
  std::printf(
      "[ measured ] spinning sleeve: stop at %.9f s (closed form %.9f), kinetic %.12f -> %.12f J "
      "(%.12f -> %.12f), lowest %+.1e m past the stop\n",
      hit.time, std::sqrt(2 * d / g), hit.kinetic_before, hit.kinetic_after, spin + m * g * d, spin,
      -d - track.lowest);
  EXPECT_NEAR(hit.time, std::sqrt(2 * d / g), 1e-9);
  EXPECT_NEAR(hit.approach_speed, std::sqrt(2 * g * d), 1e-9);
  EXPECT_NEAR(hit.kinetic_before, spin + m * g * d, 1e-9);
  EXPECT_NEAR(hit.kinetic_after, spin, 1e-9);  // the stop takes the fall, not the spin
  EXPECT_NEAR(r.summary.contacts->impact_loss, m * g * d, 1e-9);
  EXPECT_GE(track.lowest, -d - 1e-12);
  EXPECT_NEAR(coordinate_at(jl, r.end.q), -d, 1e-12);  // resting on the stop
  // What the impact took is all the energy lost: E(end) = E0 - m g d.
  EXPECT_NEAR(r.final_energy_change, -m * g * d, 1e-9);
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

// The Panda falls from its ready pose under gravity with its dampers and its
// URDF limits, on by default (models/panda_dampers.yaml): the elbow and
// joints 1, 3, 5 and 7 reach their stops. At every step end each joint is
// inside its URDF range to 1e-9 rad, no step gains energy (the dampers and
// the dead-stop impacts only take it: docs/theory.md, the impact law), the
// energy account's balance E - E0 + dissipated stays at round-off (what the
// energy lost went to is accounted, step by step) and no impact gains
// kinetic energy.
void expect_panda_held_by_its_limits(double duration) {
  const Model model = load_model(model_path("panda_dampers.yaml"));
  std::vector<const JointLimit*> limits;
  for (const auto& c : model.system.unilateral_constraints())
    if (const auto* jl = dynamic_cast<const JointLimit*>(c.get())) limits.push_back(jl);
  ASSERT_EQ(limits.size(), 8u);  // panda_joint1 .. 7 and one finger (the other mimics it)
  struct Track final : Observer {
    std::vector<const JointLimit*> limits;
    const Scheme* scheme = nullptr;
    const System* system = nullptr;
    double e0 = 0.0;
    double worst = 0.0;          // rad, the largest excursion past a stop
    double worst_balance = 0.0;  // J, the largest |E - E0 + dissipated - supplied|
    void on_start(const System& s, const State& x) override {
      system = &s;
      e0 = s.energy(x.q, x.v);
    }
    void on_step(const State& s, const Sample&, const MetricsAccumulator&) override {
      for (const JointLimit* jl : limits) {
        Vector q(jl->local_size());
        gather(*jl, s.q, q);
        const double x = jl->coordinate(q);
        worst = std::max({worst, jl->lower() - x, x - jl->upper()});
      }
      const EnergyAccount& a = *scheme->energy_account();
      worst_balance = std::max(worst_balance,
                               std::abs(system->energy(s.q, s.v) - e0 + a.dissipated - a.supplied));
    }
  } track;
  track.limits = limits;
  auto scheme = make_scheme(model.system, SchemeSpec{});
  ASSERT_NE(scheme->contacts(), nullptr);
  track.scheme = scheme.get();
  EnergyTrack energy;
  energy.next = &track;
  RunOptions o;
  o.dt = model.simulation.dt;
  o.duration = duration;
  const RunSummary summary = simulate(model.system, *scheme, model.initial.state, o, &energy);
  ASSERT_TRUE(summary.completed) << (summary.failure ? summary.failure->reason : "");
  std::printf(
      "[ measured ] Panda with its limits, %g s: %ld impacts, worst excursion %.2e rad, "
      "largest one-step energy change %.2e J, worst balance %.2e J, dissipated %.4g J\n",
      duration, summary.contacts->impacts, track.worst, energy.largest_rise, track.worst_balance,
      scheme->energy_account()->dissipated);
  EXPECT_LE(track.worst, 1e-9);  // rad
  EXPECT_GE(summary.contacts->impacts, 4);
  EXPECT_LE(energy.largest_rise, 0.0);  // J (measured: every step loses >= 2.3e-9 J)
  // J, of a 126 J energy scale: round-off (measured 6.7e-13, 1.16e-12 once
  // Newton took one more step where its polish would stop short of round-off,
  // newton.cpp; 4.9e-13 now).
  EXPECT_LT(track.worst_balance, 2e-12);
  EXPECT_GT(scheme->energy_account()->dissipated, 0.0);
  for (const ImpactEvent& e : scheme->contacts()->events)
    EXPECT_LE(e.kinetic_after, e.kinetic_before + 1e-14 * (1.0 + e.kinetic_before))
        << "impact at t = " << e.time;
}

// The impact law two ways on the Panda with its stops (108 coordinates,
// 111 bilateral rows): the sparse saddle-point system the contact scheme
// uses on robots against the dense Schur complement H M^-1 H^T, with no
// stop held and with one held (its row released or kept in the sparse
// system's pattern): the same tangential velocity and the same jump of
// another stop, the same energy loss (e = 0.5), the sparse one closer to
// the held rows' velocity space.
TEST(PandaDampers, SparseImpactLawIsTheDenseOne) {
  const Model model = load_model(std::string(HAMILTON_MODELS_DIR) + "/panda_dampers.yaml");
  const System& sys = model.system;
  const State& s = model.initial.state;
  const int n = sys.coordinate_count(), m = sys.constraint_count();
  const int u = sys.unilateral_row_count();
  ASSERT_GE(n, 36);
  const FactoredMass mass(sys.mass_matrix());
  Matrix Gb(m, n), Gu = Matrix::Zero(u, n);
  sys.constraint_jacobian(s.q, s.t, Gb);
  std::vector<const Constraint*> unilateral;
  for (std::size_t c = 0; c < sys.unilateral_constraints().size(); ++c) {
    const Constraint& con = *sys.unilateral_constraints()[c];
    unilateral.push_back(&con);
    Vector q(con.local_size());
    Matrix G(con.rows(), con.local_size());
    gather(con, s.q, q);
    con.jacobian(q, s.t, G);
    for (int j = 0; j < con.local_size(); ++j)
      Gu.block(sys.unilateral_row_offset(c), con.dofs()[static_cast<std::size_t>(j)], con.rows(),
               1) += G.col(j);
  }
  SaddlePointSystem saddle(sys, {}, unilateral);
  Vector v(n);
  for (int i = 0; i < n; ++i) v[i] = std::sin(1.0 + 0.7 * i);  // any velocity, defect and all
  for (const int held : {-1, 0}) {
    SCOPED_TRACE(held < 0 ? "no stop held" : "stop row 0 held");
    Matrix H(m + (held < 0 ? 0 : 1), n);
    H.topRows(m) = Gb;
    if (held >= 0) H.row(m) = Gu.row(held);
    for (int r = 0; r < u; ++r) saddle.set_held(m + r, r == held);
    saddle.set_configuration(s.q, s.t);
    ASSERT_EQ(saddle.factorize(), FactorStatus::Ok);
    const ImpactLaw dense(mass, H), sparse(mass, saddle);
    const Vector vt_dense = dense.tangential(v), vt_sparse = sparse.tangential(v);
    // The dense law leaves |H v_T| at 1.2e-11 |v| here (its Schur complement
    // H M^-1 H^T squares H's conditioning), the sparse one at 2e-15 |v|.
    std::printf(
        "[ measured ] impact law, %s: |v_T sparse - dense| %.1e, |H v_T| sparse %.1e, "
        "dense %.1e (|v| %.1f)\n",
        held < 0 ? "no stop held" : "one stop held", (vt_sparse - vt_dense).norm(),
        (H * vt_sparse).norm(), (H * vt_dense).norm(), v.norm());
    EXPECT_LT((H * vt_sparse).norm(), 1e-13 * v.norm()) << "v_T in {H v = 0}";
    EXPECT_LT((vt_sparse - vt_dense).norm(), 1e-10 * v.norm());
    const Vector g = Gu.row(u - 1).transpose();
    const ImpactJump jd = dense.jump(v, vt_dense, g, 0.5), js = sparse.jump(v, vt_sparse, g, 0.5);
    EXPECT_LT((js.v_plus - jd.v_plus).norm(), 1e-12 * v.norm());
    EXPECT_NEAR(js.inverse_mass, jd.inverse_mass, 1e-12 * jd.inverse_mass);
    EXPECT_NEAR(js.loss, jd.loss, 1e-12 * std::abs(jd.loss) + 1e-15);
    EXPECT_GT(jd.loss, 0.0);
  }
}

TEST(PandaDampers, HeldByItsLimitsForOneAndAHalfSeconds) { expect_panda_held_by_its_limits(1.5); }
TEST(PandaDampersLong, HeldByItsLimitsForThreeSeconds) { expect_panda_held_by_its_limits(3.0); }

// The whipping chain with dead stops (models/hard_cases/
// whipping_chain_with_limits.yaml: the S3 chain, stops at +-0.5 rad, e = 0)
// at its 1 ms step, on every hinge and on the root hinge alone: the stops
// catch the chain, neighbouring stops are hit microseconds apart while the
// free end whips, and the held rows' step multipliers alternate in sign
// (docs/stability.md). At every step end each stopped angle is inside its
// stops to 1e-9 rad, and the energy is accounted to round-off in the impact
// law's own terms: each impact takes its closed-form (g v_T)^2 / (2 W) of
// kinetic energy, no more and no other, so E - E0 is minus their sum
// (gravity is the only force; docs/theory.md, the impact law).
void expect_whipping_chain_held_by_its_stops(const std::string& text, double duration) {
  const Model model = load_yaml_model_from_string(text, "whipping_chain_with_limits.yaml");
  std::vector<const JointLimit*> limits;
  for (const auto& c : model.system.unilateral_constraints())
    if (const auto* jl = dynamic_cast<const JointLimit*>(c.get())) limits.push_back(jl);
  ASSERT_FALSE(limits.empty());
  struct Track final : Observer {
    std::vector<const JointLimit*> limits;
    double worst = 0.0;  // rad, the largest excursion past a stop
    void on_step(const State& s, const Sample&, const MetricsAccumulator&) override {
      for (const JointLimit* jl : limits) {
        const double x = coordinate_at(*jl, s.q);
        worst = std::max({worst, jl->lower() - x, x - jl->upper()});
      }
    }
  } track;
  track.limits = limits;
  const ContactRun r = run(model, duration, model.simulation.dt, &track);
  ASSERT_TRUE(r.summary.completed) << (r.summary.failure ? r.summary.failure->reason : "");
  ASSERT_EQ(static_cast<long>(r.events.size()), r.summary.contacts->impacts);
  double predicted = 0.0;
  for (const ImpactEvent& e : r.events) {
    EXPECT_NEAR(e.kinetic_before - e.kinetic_after, e.predicted_loss,
                1e-12 * (1.0 + e.kinetic_before))
        << "impact at t = " << e.time;
    EXPECT_GE(e.predicted_loss, 0.0);
    predicted += e.predicted_loss;
  }
  const double scale = model.simulation.energy_scale;  // J, N m g L
  std::printf(
      "[ measured ] whipping chain, %zu stops, %g s: %ld impacts, worst excursion %.2e rad, "
      "E - E0 + impact losses %.2e J of %.3g J taken\n",
      limits.size(), duration, r.summary.contacts->impacts, track.worst,
      r.final_energy_change + predicted, predicted);
  EXPECT_LE(track.worst, 1e-9);  // rad
  EXPECT_GE(r.summary.contacts->impacts, 4);
  EXPECT_LT(std::abs(r.final_energy_change + predicted), 1e-12 * scale);
}

// The chain's text with the stops on the root hinge only (the first
// `limits:` entry kept).
std::string with_root_stops_only(std::string text) {
  const std::string entry = "    limits: [-0.5, 0.5]\n";
  const std::size_t first = text.find(entry);
  for (std::size_t at = text.find(entry, first + 1); at != std::string::npos;
       at = text.find(entry, at))
    text.erase(at, entry.size());
  return text;
}

TEST(ContactHardCases, WhippingChainHeldByStopsOnEveryHinge) {
  expect_whipping_chain_held_by_its_stops(
      read_model_file(model_path("hard_cases/whipping_chain_with_limits.yaml")), 0.65);
}

TEST(ContactHardCases, WhippingChainHeldByItsRootStops) {
  const std::string text = with_root_stops_only(
      read_model_file(model_path("hard_cases/whipping_chain_with_limits.yaml")));
  ASSERT_EQ(load_yaml_model_from_string(text, "root_stops.yaml").system.unilateral_row_count(), 2);
  expect_whipping_chain_held_by_its_stops(text, 2.0);
}

// Newton's cradle as shipped (models/newtons_cradle.yaml): the released ball
// meets the row at the bottom with v = sqrt(2 g L (1 - cos 0.3)); each
// collision of the row is four sequential elastic impacts at one instant,
// each passing v on (docs/theory.md, simultaneous impacts), after which the
// balls left behind are still and the one at the far end carries v; the
// discrete energy stays at round-off over the run.
TEST(NewtonsCradle, TheLastBallLeavesWithTheFirstBallsVelocity) {
  const Model model = load_model(model_path("newtons_cradle.yaml"));
  const double g = 9.81, L = 0.3, m = 0.1;
  const double v = std::sqrt(2 * g * L * (1 - std::cos(0.3)));  // m/s at the bottom
  struct Track final : Observer {
    const System* system = nullptr;
    const ContactTally* tally = nullptr;
    long seen = 0;  // impacts before this step
    int collisions = 0;
    double still = 0.0;  // m/s, the largest horizontal speed of the balls left behind
    void on_start(const System& s, const State&) override { system = &s; }
    void on_step(const State& x, const Sample&, const MetricsAccumulator&) override {
      if (tally->impacts == seen) return;
      seen = tally->impacts;
      // Just after a collision: the balls it left behind are still. Which
      // end moves on alternates: ball 5 after odd collisions, ball 1 after even.
      ++collisions;
      const int moving = collisions % 2 ? 4 : 0;
      for (int b = 0; b < 5; ++b)
        if (b != moving) still = std::max(still, std::abs(x.v[3 * b]));
    }
  } track;
  SchemeSpec spec;
  auto scheme = make_scheme(model.system, spec);
  track.tally = scheme->contacts();
  EnergyTrack energy;
  energy.next = &track;
  RunOptions o;
  o.dt = model.simulation.dt;
  o.duration = model.simulation.duration;
  const RunSummary summary = simulate(model.system, *scheme, model.initial.state, o, &energy);
  ASSERT_TRUE(summary.completed) << (summary.failure ? summary.failure->reason : "");
  const auto& events = scheme->contacts()->events;
  ASSERT_EQ(events.size() % 4, 0u);
  ASSERT_GE(events.size(), 32u);  // 9 collisions in 5 s (a half period is 0.55 s)
  EXPECT_EQ(summary.contacts->impacts, long(events.size()));
  for (std::size_t k = 0; k < events.size(); ++k) {
    const ImpactEvent& e = events[k];
    EXPECT_EQ(e.time, events[k - k % 4].time) << "impact " << k;   // four at one instant
    EXPECT_NEAR(e.approach_speed, v, 1e-6 * v) << "impact " << k;  // the exchange passes v on
    EXPECT_NEAR(e.kinetic_after, e.kinetic_before, 1e-16) << "impact " << k;  // J
    EXPECT_FALSE(e.came_to_rest);
  }
  // The rows hit run left to right, then right to left.
  EXPECT_EQ(events[0].row, 0);
  EXPECT_EQ(events[3].row, 3);
  EXPECT_EQ(events[4].row, 3);
  EXPECT_EQ(events[7].row, 0);
  EXPECT_EQ(track.collisions, int(events.size() / 4));
  // Still along the row; what is left of their velocity is the step's O(h^2)
  // defect along the strings, which the impact law carries through.
  EXPECT_LT(track.still, 1e-12);                        // m/s
  EXPECT_LT(energy.largest_change, 1e-12 * m * g * L);  // J: round-off of the run
  EXPECT_GE(summary.contacts->min_gap, -1e-12);
}

// Hard case, many simultaneous contacts: a row of ten touching balls (free,
// no gravity) hit at both ends at once by two balls at +-v. The sequential
// rule passes each impulse through the row; in the end the two outer balls
// leave with -v and +v and the row is still, with the momentum (zero) and
// the kinetic energy exact at every step.
TEST(ContactHardCases, ARowOfTenHitAtBothEndsAtOnce) {
  const double r = 0.05, v = 0.7;
  std::string text = "bodies:\n";
  const int n = 12;  // the outer two and the ten of the row
  for (int i = 0; i < n; ++i) {
    const double x = i == 0 ? -0.1 : i == n - 1 ? 2 * r * (n - 1) + 0.1 : 2 * r * i;
    const double vx = i == 0 ? v : i == n - 1 ? -v : 0.0;
    text += "  - {name: b" + std::to_string(i) + ", type: particle, mass: 0.2, position: [" +
            std::to_string(x) + ", 0, 0], velocity: [" + std::to_string(vx) + ", 0, 0]}\n";
  }
  text += "joints:\n";
  for (int i = 0; i + 1 < n; ++i)
    text += "  - {name: c" + std::to_string(i) + ", type: sphere_contact, bodies: [b" +
            std::to_string(i) + ", b" + std::to_string(i + 1) +
            "], radius_A: 0.05, radius_B: 0.05, restitution: 1}\n";
  const Model model = load_yaml_model_from_string(text, "row_of_ten.yaml");
  struct Track final : Observer {
    double worst_momentum = 0.0;
    void on_step(const State& x, const Sample&, const MetricsAccumulator&) override {
      double p = 0.0;
      for (int i = 0; i < 12; ++i) p += 0.2 * x.v[3 * i];
      worst_momentum = std::max(worst_momentum, std::abs(p));
    }
  } track;
  const ContactRun run_ = run(model, 0.5, 1e-3, &track);
  ASSERT_TRUE(run_.summary.completed);
  // Both balls arrive at t = 0.1 / v. The left impulse runs through the row
  // (10 impacts), the last ball and the right one exchange +-v (1), and the
  // returning impulse runs back out (10).
  ASSERT_EQ(run_.events.size(), 21u);
  for (const ImpactEvent& e : run_.events) EXPECT_NEAR(e.time, 0.1 / v, 1e-12);
  EXPECT_LT(track.worst_momentum, 1e-15);          // kg m/s
  EXPECT_LT(run_.max_energy_change, 1e-15);        // J of 0.098 J
  EXPECT_NEAR(run_.end.v[0], -v, 1e-14);           // the left ball leaves at -v
  EXPECT_NEAR(run_.end.v[3 * (n - 1)], v, 1e-14);  // the right one at +v
  for (int i = 1; i + 1 < n; ++i) EXPECT_NEAR(run_.end.v[3 * i], 0.0, 1e-14) << "ball " << i;
}

// A universal joint's first angle against its stops: a bar hung from the
// world by a Hooke joint, swinging about both axes under gravity, with
// angle_x held in [-0.2, 0.25] rad (e = 0.5). The limit's angle is the one
// the joint itself reports (joint_coordinates), and it never leaves the range.
TEST(JointLimits, UniversalJointAngleStaysInsideItsStops) {
  const std::string text = R"(
bodies:
  - {name: bar, type: rigid_body, mass: 1.0, centre_of_mass: [0, 0, -0.4],
     inertia: {ixx: 0.05, iyy: 0.05, izz: 0.002}, position: [0, 0, 1],
     angular_velocity: [2.0, 1.5, 0]}
joints:
  - {name: cross, type: universal, bodies: [world, bar], frame_A: {position: [0, 0, 1]}}
  - {name: stop, type: joint_limit, joint: cross, coordinate: angle_x, lower: -0.2, upper: 0.25,
     restitution: 0.5}
effects:
  - {type: gravity, acceleration: [0, 0, -9.81]}
)";
  const Model model = load_yaml_model_from_string(text, "universal_stop.yaml");
  const auto& jl = dynamic_cast<const JointLimit&>(*model.system.find_constraint("stop"));
  const Constraint& cross = *model.system.find_constraint("cross");
  struct Track final : Observer {
    const JointLimit* jl;
    const Constraint* cross;
    double lowest = 1e9, highest = -1e9, mismatch = 0.0;
    void on_step(const State& s, const Sample&, const MetricsAccumulator&) override {
      Vector q(jl->local_size()), v(jl->local_size());
      gather(*jl, s.q, q);
      gather(*jl, s.v, v);
      const double a = jl->coordinate(q);
      Vector position(2), rate(2);
      joint_coordinates_at(*cross, *joint_coordinates_of(*cross), s.q, s.v, position, rate);
      mismatch = std::max(mismatch, std::abs(a - position[0]));
      lowest = std::min(lowest, a);
      highest = std::max(highest, a);
    }
  } track;
  track.jl = &jl;
  track.cross = &cross;
  const ContactRun r = run(model, 2.0, 1e-3, &track);
  ASSERT_TRUE(r.summary.completed);
  EXPECT_GE(r.summary.contacts->impacts, 2);
  EXPECT_GE(track.lowest, -0.2 - 1e-12);
  EXPECT_LE(track.highest, 0.25 + 1e-12);
  EXPECT_LT(track.mismatch, 1e-14);  // rad
  EXPECT_LE(r.largest_rise, 1e-14);  // J: impacts only take energy
}

// The schemes that cannot hold a stop (CVODE, IDA, midpoint, the composed
// endpoint step) run the pendulum with stops until it reaches one: up to
// there the stops exert no force, so the run is the same as without them,
// and it ends at the first step end past the stop, where the endpoint step
// (which locates the impact inside its step) has its first impact, with a
// reason naming the stop and the switch.
TEST(JointLimits, SchemesThatCannotHoldAStopRunUntilTheyReachIt) {
  const Model with = load_yaml_model_from_string(rod_with_stops("", "", true), "stops.yaml");
  const double dt = 1e-3;
  const double impact = run(with, 1.5, dt).events.at(0).time;  // s, the endpoint step's
  for (const char* name : {"cvode", "ida", "midpoint", "endpoint order 4"}) {
    SCOPED_TRACE(name);
    SchemeSpec spec;
    spec.name = std::string(name).substr(0, std::string(name).find(' '));
    if (std::string(name).find("order") != std::string::npos) spec.order = 4;
    auto scheme = make_scheme(with.system, spec);
    EXPECT_NE(scheme->description().find("stops when a contact or joint limit is reached"),
              std::string::npos)
        << scheme->description();
    RunOptions o;
    o.dt = dt;
    o.duration = 1.5;
    const RunSummary r = simulate(with.system, *scheme, with.initial.state, o);
    ASSERT_FALSE(r.completed);
    ASSERT_TRUE(r.failure.has_value());
    EXPECT_EQ(r.failure->status, StepStatus::ContactReached);
    EXPECT_EQ(
        r.failure->reason.find("'hinge.limits' (lower limit -0.5 rad of 'hinge') reached: the " +
                               spec.name + " scheme"),
        0u)
        << r.failure->reason;
    EXPECT_NE(r.failure->reason.find("include: {joint_limits: false}"), std::string::npos);
    // The step that passes the stop, which starts at the failure's time (the
    // baselines' errors are far below the 1.6 mrad the rod turns in a step).
    EXPECT_LT(r.failure->time, impact) << r.failure->reason;
    EXPECT_GE(r.failure->time + dt, impact) << r.failure->reason;
  }
}

// Before the stop is reached a guarded run is the run without the stops:
// the same states, bit for bit (the rows are not among the baseline's
// equations, and the guard only reads the gaps).
TEST(JointLimits, AGuardedRunIsTheRunWithoutTheStopsUntilOneIsReached) {
  const Model with = load_yaml_model_from_string(rod_with_stops("", "", true), "stops.yaml");
  std::string free = rod_with_stops("", "", true);
  free.replace(free.find(", limits: [-0.5, 1.0]"), std::string(", limits: [-0.5, 1.0]").size(), "");
  const Model without = load_yaml_model_from_string(free, "no_stops.yaml");
  ASSERT_EQ(without.system.unilateral_row_count(), 0);
  SchemeSpec spec;
  spec.name = "cvode";
  auto guarded = make_scheme(with.system, spec);
  auto plain = make_scheme(without.system, spec);
  guarded->initialize(with.initial.state);
  plain->initialize(without.initial.state);
  for (int k = 0; k < 100; ++k) {  // 0.1 s: the rod has turned 0.05 rad of the 0.5 to its stop
    ASSERT_TRUE(guarded->advance(1e-3).ok());
    ASSERT_TRUE(plain->advance(1e-3).ok());
  }
  EXPECT_EQ(guarded->state().q, plain->state().q);
  EXPECT_EQ(guarded->state().v, plain->state().v);
}

// A model without contacts or stops is stepped by the plain endpoint step,
// not through the contact scheme: it pays nothing for them. The same rod
// with its stops is wrapped.
TEST(JointLimits, AModelWithoutUnilateralRowsIsNotWrapped) {
  std::string free = rod_with_stops("", "", true);
  free.replace(free.find(", limits: [-0.5, 1.0]"), std::string(", limits: [-0.5, 1.0]").size(), "");
  const Model without = load_yaml_model_from_string(free, "no_stops.yaml");
  const Model with = load_yaml_model_from_string(rod_with_stops("", "", true), "stops.yaml");
  const auto plain = make_scheme(without.system, SchemeSpec{});
  const auto wrapped = make_scheme(with.system, SchemeSpec{});
  EXPECT_EQ(plain->contacts(), nullptr);
  EXPECT_EQ(dynamic_cast<const ContactScheme*>(plain.get()), nullptr);
  EXPECT_NE(dynamic_cast<const ContactScheme*>(wrapped.get()), nullptr);
}

// A start outside a stop is refused by every scheme, with the stop and the switch.
TEST(JointLimits, AStartOutsideAStopIsRefused) {
  std::string text = rod_with_stops("", "", true);
  text.replace(text.find("rpy: [0, 0, 0]"), 14,
               "rpy: [0, 0.7, 0]");  // 0.7 rad below the horizontal
  const Model model = load_yaml_model_from_string(text, "outside.yaml");
  for (const char* name : {"endpoint", "cvode"}) {
    const auto what = testing::start_refusal(model, name);
    if (!what) {
      ADD_FAILURE() << name << ": a start 0.2 rad past the stop was accepted";
      continue;
    }
    EXPECT_NE(what->find("'hinge.limits': the lower limit -0.5 rad of 'hinge' is violated by 0.2"),
              std::string::npos)
        << *what;
    EXPECT_NE(what->find("include: {joint_limits: false}"), std::string::npos) << *what;
  }
}

}  // namespace
}  // namespace hamilton
