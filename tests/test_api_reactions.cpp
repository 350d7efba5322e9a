// Joint reaction forces from the step multipliers (hamilton/reaction_forces.hpp)
// against hand-computed statics and the bowl's normal force (paper Eq. 8);
// the reduced step's recovered multipliers against the augmented step's.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "bodies/particle.hpp"
#include "bodies/rigid_body.hpp"
#include "bowl_system.hpp"
#include "effects/gravity.hpp"
#include "hamilton/errors.hpp"
#include "hamilton/reaction_csv_writer.hpp"
#include "hamilton/simulation.hpp"
#include "joints/distance_joint.hpp"
#include "joints/revolute_joint.hpp"
#include "schemes/scheme_factory.hpp"
#include "support/bilateral_model.hpp"

namespace hamilton {
namespace {

constexpr double kG = 9.81;

// A frame whose z axis is world y (a hinge about y).
FramePlacement hinge_about_y(const Vector3& p) {
  return {p, Eigen::AngleAxisd(-M_PI / 2, Vector3::UnitX()).toRotationMatrix()};
}

InitialState at_rest(const System& s) {
  InitialState init;
  init.state.q = Vector::Zero(s.coordinate_count());
  init.state.v = Vector::Zero(s.coordinate_count());
  for (const auto& b : s.bodies())
    if (const auto* rb = dynamic_cast<const RigidBody*>(b.get()))
      init.state.q.segment(b->offset(), 12) = rb->coordinates(*rb->initial_pose());
    else
      init.state.q.segment(b->offset(), 3) = Vector3(0, 0, -1);  // the particle pendulum
  return init;
}

// A rod of mass m, length L, hanging straight down from a hinge at the origin.
TEST(Reactions, PendulumAtRestCarriesItsWeight) {
  const double m = 2.0, L = 1.5;
  System s;
  auto& rod = s.emplace_body<RigidBody>(
      "rod", m, Vector3(0, 0, -L / 2),
      Vector3(m * L * L / 12, m * L * L / 12, 1e-6).asDiagonal().toDenseMatrix());
  rod.set_initial_pose(Pose{});
  s.add_constraint(std::make_unique<RevoluteJoint>("hinge", nullptr, hinge_about_y(Vector3::Zero()),
                                                   &rod, hinge_about_y(Vector3::Zero())));
  s.add_potential(
      std::make_unique<Gravity>("gravity", std::vector<const Body*>{&rod}, Vector3(0, 0, -kG)));
  s.finalize();
  InitialState init = at_rest(s);
  Simulation sim(std::move(s), init, SimulationOptions{});
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(sim.step().ok());
  const JointReaction r = sim.reaction("hinge");
  EXPECT_EQ(r.body, "rod");
  EXPECT_NEAR((r.point - Vector3::Zero()).norm(), 0.0, 1e-14);
  // The hinge holds the weight up: +m g along world z; no torque about the pivot.
  EXPECT_NEAR(r.force_world.x(), 0.0, 1e-11);
  EXPECT_NEAR(r.force_world.y(), 0.0, 1e-11);
  EXPECT_NEAR(r.force_world.z(), m * kG, 1e-11);
  EXPECT_NEAR(r.torque_world.norm(), 0.0, 1e-11);
  // In the joint frame (z = hinge axis = world y; y = world -z).
  EXPECT_NEAR(r.force.y(), -m * kG, 1e-11);
  EXPECT_NEAR(r.force.z(), 0.0, 1e-11);
  EXPECT_NEAR(r.force_magnitude(), m * kG, 1e-11);
}

// A uniform rod (m = 1 kg, L = 1 m, S1) released from rest horizontal: at
// the release the hinge carries m g / 4 upwards (the centre of mass starts
// with acceleration 3 g / 4), from the index-1 multipliers before a step.
TEST(Reactions, RodReleasedHorizontalCarriesAQuarterOfItsWeight) {
  Simulation sim = Simulation::load(HAMILTON_MODELS_DIR "/S1_pendulum.yaml");
  const JointReaction r = sim.reaction("hinge1");
  EXPECT_NEAR((r.force_world - Vector3(0, 0, 9.81 / 4)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(r.torque_world.norm(), 0.0, 1e-12);
}

// A particle on a massless link (distance joint) hanging at rest.
TEST(Reactions, ParticleOnALinkAtRest) {
  const double m = 0.7;
  System s;
  auto& p = s.emplace_body<Particle>("bob", m);
  s.add_constraint(
      std::make_unique<DistanceJoint>("link", nullptr, Vector3::Zero(), &p, Vector3::Zero(), 1.0));
  s.add_potential(
      std::make_unique<Gravity>("gravity", std::vector<const Body*>{&p}, Vector3(0, 0, -kG)));
  s.finalize();
  const InitialState init = at_rest(s);
  Simulation sim(std::move(s), init, SimulationOptions{});
  for (int k = 0; k < 5; ++k) ASSERT_TRUE(sim.step(0.01).ok());
  const JointReaction r = sim.reaction("link");
  EXPECT_EQ(r.body, "bob");
  EXPECT_NEAR((r.force_world - Vector3(0, 0, m * kG)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((r.point - Vector3(0, 0, -1)).norm(), 0.0, 1e-14);
}

// A beam of length L on a hinge at its left end (about world y) and a
// vertical strut (distance joint) at its right end; centre of mass at a from
// the hinge. Statically determinate: the strut carries m g a / L, the hinge
// m g (L - a) / L, and the hinge transmits no torque.
TEST(Reactions, BeamOnTwoSupports) {
  const double m = 3.0, L = 2.0, a = 0.6;
  System s;
  const Matrix3 J = Vector3(1e-4, m * L * L / 12, m * L * L / 12).asDiagonal();
  auto& beam = s.emplace_body<RigidBody>("beam", m, Vector3(a, 0, 0), J);
  beam.set_initial_pose(Pose{});
  s.add_constraint(std::make_unique<RevoluteJoint>("hinge", nullptr, hinge_about_y(Vector3::Zero()),
                                                   &beam, hinge_about_y(Vector3::Zero())));
  s.add_constraint(std::make_unique<DistanceJoint>("strut", &beam, Vector3(L, 0, 0), nullptr,
                                                   Vector3(L, 0, -1), 1.0));
  s.add_potential(
      std::make_unique<Gravity>("gravity", std::vector<const Body*>{&beam}, Vector3(0, 0, -kG)));
  s.finalize();
  const InitialState init = at_rest(s);
  Simulation sim(std::move(s), init, SimulationOptions{});
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(sim.step().ok());
  const JointReaction hinge = sim.reaction("hinge");
  const JointReaction strut = sim.reaction("strut");
  EXPECT_EQ(hinge.body, "beam");
  EXPECT_EQ(strut.body, "beam");
  EXPECT_NEAR((strut.point - Vector3(L, 0, 0)).norm(), 0.0, 1e-14);
  EXPECT_NEAR((strut.force_world - Vector3(0, 0, m * kG * a / L)).norm(), 0.0, 1e-11);
  EXPECT_NEAR((hinge.force_world - Vector3(0, 0, m * kG * (L - a) / L)).norm(), 0.0, 1e-11);
  EXPECT_NEAR(hinge.torque_world.norm(), 0.0, 1e-11);
  // The strut's reaction in the beam's axes (identity at rest).
  EXPECT_NEAR(strut.force.z(), m * kG * a / L, 1e-11);
}

// Paper Eq. 8, derived from g1 = z - a (x^2 + y^2) with m a = f - G^T lambda:
// the normal force on a particle in the bowl has magnitude
//   N = m (g + 2 a (u^2 + v^2)) / sqrt(1 + 4 a^2 (x^2 + y^2)),
// i.e. |lambda| |grad g1|. Evaluated at the step midpoint (qm, vm = dq/h)
// it is compared with the reaction of the step's multiplier.
double eq8_normal_force(double a, const Vector3& x, const Vector3& v) {
  const double r2 = x.x() * x.x() + x.y() * x.y();
  const double u2 = v.x() * v.x() + v.y() * v.y();
  return (testing::kPaperGravity + 2 * a * u2) / std::sqrt(1 + 4 * a * a * r2);
}

double max_normal_force_error(double h) {
  testing::Bowl bowl = testing::make_bowl();
  InitialState init;
  init.state = bowl.initial;
  SimulationOptions o;
  o.dt = h;
  Simulation sim(std::move(bowl.system), init, o);
  double worst = 0.0;
  while (sim.time() < 5.0 - 1e-12) {
    const Vector3 q1 = sim.state().q;
    EXPECT_TRUE(sim.step().ok());
    const Vector3 q2 = sim.state().q;
    const double N = eq8_normal_force(0.5, 0.5 * (q1 + q2), (q2 - q1) / h);
    worst = std::max(worst, std::abs(sim.reaction("bowl").force_magnitude() - N));
  }
  return worst;
}

TEST(Reactions, BowlNormalForceMatchesPaperEq8AtSecondOrder) {
  const double e1 = max_normal_force_error(0.004);
  const double e2 = max_normal_force_error(0.002);
  const double e3 = max_normal_force_error(0.001);
  std::printf("bowl normal force: max |N - Eq8| = %.3e, %.3e, %.3e N at h = 4, 2, 1 ms\n", e1, e2,
              e3);
  EXPECT_LT(e3, 1e-4);
  EXPECT_NEAR(e1 / e2, 4.0, 0.4);
  EXPECT_NEAR(e2 / e3, 4.0, 0.4);
}

// CVODE's multiplier belongs to its state (not to a step): the reaction is
// Eq. 8 at that state, to round-off.
TEST(Reactions, CvodeMultiplierIsTheForceAtTheState) {
  testing::Bowl bowl = testing::make_bowl();
  InitialState init;
  init.state = bowl.initial;
  SimulationOptions o;
  o.scheme.name = "cvode";
  o.dt = 0.01;
  Simulation sim(std::move(bowl.system), init, o);
  ASSERT_TRUE(sim.run(1.0).completed());
  const double N = eq8_normal_force(0.5, sim.state().q, sim.state().v);
  EXPECT_NEAR(sim.reaction("bowl").force_magnitude(), N, 1e-9 * N);
}

// multibody-sim run --reactions: the CSV writer through simulate(); the row
// at t = 0 is the released rod's m g / 4 (magnitude of the joint-frame components).
TEST(Reactions, CsvWriterThroughSimulate) {
  Model model = load_model(HAMILTON_MODELS_DIR "/S1_pendulum.yaml");
  auto scheme = make_scheme(model.system, SchemeSpec{});
  const std::string path = ::testing::TempDir() + "reactions.csv";
  {
    ReactionCsvWriter writer(path, *scheme);
    RunOptions o;
    o.duration = 0.01;
    o.energy_scale = model.simulation.energy_scale;
    ASSERT_TRUE(simulate(model.system, *scheme, model.initial.state, o, &writer).completed);
  }
  std::ifstream in(path);
  std::string header, row;
  std::getline(in, header);  // the first line: no comment lines before it
  std::getline(in, row);
  EXPECT_EQ(header, "t,hinge1.Fx,hinge1.Fy,hinge1.Fz,hinge1.Tx,hinge1.Ty,hinge1.Tz");
  std::stringstream cells(row);
  std::vector<double> v;
  for (std::string c; std::getline(cells, c, ',');) v.push_back(std::stod(c));
  ASSERT_EQ(v.size(), 7u);
  EXPECT_NEAR(std::hypot(v[1], v[2], v[3]), 9.81 / 4, 1e-12);
  int rows = 1;
  while (std::getline(in, row)) ++rows;
  EXPECT_EQ(rows, 11);  // t = 0 and 10 steps
  Model bowl = load_model(HAMILTON_MODELS_DIR "/bowl.yaml");
  SchemeSpec implicit_spec;
  implicit_spec.name = "implicit";
  auto implicit = make_scheme(bowl.system, implicit_spec);
  EXPECT_THROW(ReactionCsvWriter(path, *implicit), ModelError);
}

// ---- The reduced step's reactions against the augmented step's ----

// The models the reduced step serves, closed loops first (their cut joints'
// multipliers come from the Newton solve, the tree joints' from the recovery
// after it), joint limits off (bilateral_model.hpp).
const char* const kReducedModels[] = {
    "S4_fourbar.yaml",    "slider_crank.yaml",       "bricard.yaml",      "spatial_fourbar.yaml",
    "S1_pendulum.yaml",   "S2_double_pendulum.yaml", "S3_chain_N10.yaml", "urdf/ur5_robot.urdf",
    "panda_dampers.yaml", "joint_gallery.yaml",      "screw_jack.yaml",   "heavy_top.yaml"};

std::string model_file(const std::string& name) { return HAMILTON_MODELS_DIR "/" + name; }

std::unique_ptr<Scheme> endpoint_step(const System& system, const char* formulation) {
  SchemeSpec spec;
  spec.formulation = formulation;
  auto s = make_scheme(system, spec);
  EXPECT_EQ(s->description().find("reduced") != std::string::npos,
            std::string(formulation) == "reduced")
      << s->description();
  return s;
}

// The largest difference of two sets of joint reactions, relative to the
// largest force, and to the largest torque or force times `reach` (m).
struct ReactionGap {
  double force = 0.0, torque = 0.0;
  void include(const std::vector<JointReaction>& a, const std::vector<JointReaction>& b,
               double reach) {
    double F = 0.0, T = 0.0, dF = 0.0, dT = 0.0;
    for (std::size_t j = 0; j < a.size(); ++j) {
      F = std::max(F, a[j].force_world.norm());
      T = std::max(T, a[j].torque_world.norm());
      dF = std::max(dF, (a[j].force_world - b[j].force_world).norm());
      dT = std::max(dT, (a[j].torque_world - b[j].torque_world).norm());
    }
    force = std::max(force, dF / std::max(F, 1e-300));
    torque = std::max(torque, dT / std::max({T, F * reach, 1e-300}));
  }
  double worst() const { return std::max(force, torque); }
};

double reach_of(const State& s) { return std::max(1.0, s.q.cwiseAbs().maxCoeff()); }

// A model the reduced step serves (limits off) and an augmented step started
// at its state.
struct ReducedCase {
  explicit ReducedCase(const char* name)
      : model(bilateral_model(model_file(name))),
        h(model.simulation.dt),
        augmented(endpoint_step(model.system, "augmented")) {
    augmented->initialize(model.initial.state);
  }
  Model model;
  double h;
  std::unique_ptr<Scheme> augmented;
};

// Through the API: the first step of a reduced Simulation from the model's
// state reports the augmented Simulation's reactions, to 1e-9 relative.
TEST(ReducedReactions, FirstStepThroughTheApiAsTheAugmentedStep) {
  for (const char* name : kReducedModels) {
    SCOPED_TRACE(name);
    std::vector<JointReaction> r[2];
    double reach = 1.0;
    int i = 0;
    for (const char* formulation : {"augmented", "reduced"}) {
      Model m = bilateral_model(model_file(name));
      SimulationOptions o = Simulation::options_of(m);
      o.scheme.formulation = formulation;
      Simulation sim(std::move(m), o);
      ASSERT_TRUE(sim.step().ok());
      r[i++] = sim.reactions();
      reach = reach_of(sim.state());
    }
    ReactionGap gap;
    gap.include(r[0], r[1], reach);
    EXPECT_LE(gap.worst(), 1e-9);
  }
}

// Step by step: at every step of 100 of an augmented run, a reduced step
// from the same state gives the augmented step's reactions (1e-9 relative).
TEST(ReducedReactions, EveryStepFromTheSameStateAsTheAugmentedStep) {
  for (const char* name : kReducedModels) {
    SCOPED_TRACE(name);
    ReducedCase c(name);
    const System& sys = c.model.system;
    const double h = c.h;
    Scheme& augmented = *c.augmented;
    auto reduced = endpoint_step(sys, "reduced");
    ReactionGap gap;
    for (int k = 0; k < 100; ++k) {
      const State start = augmented.state();
      reduced->initialize(start);
      ASSERT_TRUE(augmented.advance(h).ok() && reduced->advance(h).ok()) << "step " << k;
      const State& a = augmented.state();
      const State& r = reduced->state();
      gap.include(joint_reactions(sys, start.q, a.q, a.t, h, a.lambda),
                  joint_reactions(sys, start.q, r.q, r.t, h, r.lambda), reach_of(a));
    }
    std::printf("%s: one step from the same state, reactions apart %.2e (forces), %.2e (torques)\n",
                name, gap.force, gap.torque);
    EXPECT_LE(gap.worst(), 1e-9);
  }
}

// Two whole runs: the reduced run's reactions leave the augmented run's as
// far as an augmented run's leave those of the same run started 1e-15
// (relative) away: round-off, not a different step. Already after 10 steps
// the perturbed run's reactions are 4e-16 to 5e-9 apart (a q off by eps |q|
// moves v2 = 2 dq / h - v1 by 2 eps |q| / h and the multipliers, the force
// M dv / h, by that over h), and the gap grows with the motion up to 10x
// over 1000 steps. So two runs agree to 1e-9 only where round-off allows.
TEST(ReducedReactions, RunsApartAsRoundOffPerturbedRunsAre) {
  for (const char* name : kReducedModels) {
    SCOPED_TRACE(name);
    ReducedCase c(name);
    const Model& m = c.model;
    const System& sys = m.system;
    const double h = c.h;
    Scheme& augmented = *c.augmented;
    auto perturbed = endpoint_step(sys, "augmented");
    auto reduced = endpoint_step(sys, "reduced");
    reduced->initialize(m.initial.state);
    State start = m.initial.state;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (Index i = 0; i < start.q.size(); ++i) start.q[i] *= 1.0 + 1e-15 * u(rng);
    perturbed->initialize(start);
    Vector qa = m.initial.state.q, qp = start.q, qr = qa;
    ReactionGap by_perturbation, by_formulation;
    std::string growth;
    for (int k = 1; k <= 1000; ++k) {
      ASSERT_TRUE(augmented.advance(h).ok() && perturbed->advance(h).ok() &&
                  reduced->advance(h).ok())
          << "step " << k;
      const State& a = augmented.state();
      const State& p = perturbed->state();
      const State& r = reduced->state();
      const auto ra = joint_reactions(sys, qa, a.q, a.t, h, a.lambda);
      by_perturbation.include(ra, joint_reactions(sys, qp, p.q, p.t, h, p.lambda), reach_of(a));
      by_formulation.include(ra, joint_reactions(sys, qr, r.q, r.t, h, r.lambda), reach_of(a));
      qa = a.q, qp = p.q, qr = r.q;
      if (k == 10 || k == 100 || k == 1000) {
        char line[120];
        std::snprintf(line, sizeof line, " %d steps: %.1e / %.1e;", k, by_perturbation.worst(),
                      by_formulation.worst());
        growth += line;
      }
    }
    std::printf("%s: reactions apart, augmented 1e-15 perturbed / reduced, over%s\n", name,
                growth.c_str());
    // Measured after 1000 steps: the reduced gap 0.45x (10-rod chain) to
    // 3.1x (joint gallery) the perturbed one, both 2e-11 (screw jack) to
    // 1.6e-8 (joint gallery) of the largest reaction.
    EXPECT_LE(by_formulation.worst(), 10.0 * by_perturbation.worst());
    EXPECT_LE(by_formulation.worst(), 1e-7);
  }
}

TEST(Reactions, UnknownJointIsAnActionableError) {
  Simulation sim = Simulation::load(HAMILTON_MODELS_DIR "/bowl.yaml");
  try {
    sim.reaction("nope");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("no joint named 'nope'"), std::string::npos);
  }
}

}  // namespace
}  // namespace hamilton
