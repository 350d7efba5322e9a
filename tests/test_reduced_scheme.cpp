// The reduced endpoint step (discrete null-space method) against the
// augmented one it must reproduce (docs/theory.md, reduced unknowns): the
// same trajectory, energy, constraints and multipliers, model by model; and
// the null-space matrix and reparametrization themselves, at random
// configurations.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "hamilton/hamilton_scheme.hpp"
#include "hamilton/null_space.hpp"
#include "hamilton/reaction_forces.hpp"
#include "hamilton/reduced_scheme.hpp"
#include "model/load_model.hpp"
#include "model/urdf_loader.hpp"
#include "model/yaml_loader.hpp"
#include "schemes/scheme_factory.hpp"
#include "support/bilateral_model.hpp"

namespace hamilton {
namespace {

struct Compared {
  double q = 0, v = 0, energy_augmented = 0, energy_reduced = 0, energy = 0, g = 0;
  double force = 0, torque = 0, force_size = 0, torque_size = 0;  // reactions: errors, sizes
  double step_force = 0, step_torque = 0;  // reactions of steps from the same state: errors
  double size = 0;                         // the model's size: max |q| over the run
  long iterations_augmented = 0, iterations_reduced = 0;
};

// The largest differences of two sets of joint reactions into (force, torque), and their sizes.
void compare_reactions(const std::vector<JointReaction>& a, const std::vector<JointReaction>& b,
                       double& force, double& torque, double& force_size, double& torque_size) {
  for (std::size_t j = 0; j < a.size(); ++j) {
    force_size = std::max(force_size, a[j].force_world.norm());
    torque_size = std::max(torque_size, a[j].torque_world.norm());
    force = std::max(force, (a[j].force_world - b[j].force_world).norm());
    torque = std::max(torque, (a[j].torque_world - b[j].torque_world).norm());
  }
}

// Both steps side by side over `steps` steps of h; every `probe_every`
// steps, also a fresh reduced step from the augmented run's state, whose
// reactions are compared with the augmented step's from that same state.
Compared compare(const std::string& file, int steps, double h,
                 bool exact_jacobian = ReducedOptions{}.exact_jacobian, int probe_every = 100) {
  Model m = bilateral_model(file);
  EXPECT_EQ(m.system.unilateral_row_count(), 0) << file;
  const System& sys = m.system;
  HamiltonOptions ao;
  HamiltonScheme augmented(sys, ao);
  ReducedOptions ro;
  ro.exact_jacobian = exact_jacobian;
  ReducedScheme reduced(sys, ro);
  augmented.initialize(m.initial.state);
  reduced.initialize(m.initial.state);
  const double E0 = sys.energy(m.initial.state.q, m.initial.state.v);
  const double scale = m.simulation.energy_scale > 0 ? m.simulation.energy_scale : std::abs(E0);
  Compared c;
  Vector g(sys.constraint_count());
  Vector qa = m.initial.state.q, qr = qa;  // each step's start
  const bool joints = sys.constraints().size() > sys.internal_constraint_count();
  for (int k = 0; k < steps; ++k) {
    std::unique_ptr<ReducedScheme> probe;
    if (joints && probe_every > 0 && k % probe_every == std::min(probe_every, steps) / 2) {
      probe = std::make_unique<ReducedScheme>(sys, ro);
      probe->initialize(augmented.state());
      EXPECT_TRUE(probe->advance(h).ok()) << file << " probe at step " << k;
    }
    const StepReport ra = augmented.advance(h);
    const StepReport rr = reduced.advance(h);
    EXPECT_TRUE(ra.ok()) << file << " step " << k << ": " << ra.reason;
    EXPECT_TRUE(rr.ok()) << file << " step " << k << ": " << rr.reason;
    if (!ra.ok() || !rr.ok()) break;
    c.iterations_augmented += ra.newton_iterations;
    c.iterations_reduced += rr.newton_iterations;
    const State& a = augmented.state();
    const State& r = reduced.state();
    c.size = std::max(c.size, a.q.cwiseAbs().maxCoeff());
    c.q = std::max(c.q, (a.q - r.q).cwiseAbs().maxCoeff());
    c.v = std::max(c.v, (a.v - r.v).cwiseAbs().maxCoeff());
    c.energy_augmented = std::max(c.energy_augmented, std::abs(sys.energy(a.q, a.v) - E0) / scale);
    c.energy_reduced = std::max(c.energy_reduced, std::abs(sys.energy(r.q, r.v) - E0) / scale);
    sys.constraints(r.q, r.t, g);
    if (g.size() > 0) c.g = std::max(c.g, g.cwiseAbs().maxCoeff());
    c.energy = std::max(c.energy, std::abs(sys.energy(a.q, a.v) - sys.energy(r.q, r.v)) / scale);
    if (joints) {
      const auto ja = joint_reactions(sys, qa, a.q, a.t, h, a.lambda);
      compare_reactions(ja, joint_reactions(sys, qr, r.q, r.t, h, r.lambda), c.force, c.torque,
                        c.force_size, c.torque_size);
      if (probe) {
        const State& p = probe->state();
        compare_reactions(ja, joint_reactions(sys, qa, p.q, p.t, h, p.lambda), c.step_force,
                          c.step_torque, c.force_size, c.torque_size);
      }
    }
    qa = a.q;
    qr = r.q;
  }
  return c;
}

// Every model of models/ with bilateral rows only (the bouncing balls' contacts
// run on the augmented contact step under any formulation: FallsBack below).
class ReducedMatchesAugmented : public ::testing::TestWithParam<std::string> {};
// The long chains, label `long`: 0.1 s here (the reduced step runs along
// the tree on them) and the whole second with HAMILTON_STABILITY_FULL=1
// (as the hard cases' full lengths).
class ReducedMatchesAugmentedLong : public ReducedMatchesAugmented {};

int long_steps(const std::string&) {
  const char* v = std::getenv("HAMILTON_STABILITY_FULL");
  if (v && std::string(v) == "1") return 1000;
  return 100;
}

void expect_match(const std::string& model, int steps = 1000) {
  const std::string file = std::string(HAMILTON_MODELS_DIR) + "/" + model;
  const Compared c = compare(file, steps, 1e-3);
  ::testing::Test::RecordProperty("iterations_augmented", std::to_string(c.iterations_augmented));
  ::testing::Test::RecordProperty("iterations_reduced", std::to_string(c.iterations_reduced));
  EXPECT_LE(c.q, 1e-10 * c.size) << "trajectory";
  // The stiff spring chain's energy, exact per step, carries 9e-12 of
  // accumulated round-off on the augmented step too (its hard case allows 1e-10).
  const double energy_bound = model.find("stiff_spring") != std::string::npos ? 1e-10 : 1e-13;
  EXPECT_LE(c.energy, energy_bound) << "energy, reduced against augmented";
  if (c.energy_augmented < 1e-12) {  // conservative: the reduced step conserves it too
    EXPECT_LE(c.energy_reduced, 1e-13) << "energy";
  }
  EXPECT_LE(c.g, 1e-14) << "position constraints";
  // Reactions. The step's: a reduced step from the augmented run's state
  // gives the augmented step's reactions to 1e-9 of the largest. Along the
  // two runs they are up to 2e-9 apart, and so are two augmented runs (dense
  // LU against KLU: 4e-10 to 1.3e-9), so 1e-8 there: round-off of q (eps |q| per step) enters
  // dq through the constraints, v2 = 2 dq / h - v1 carries it with gain 2/h
  // in a mode that flips sign each step and is never damped, and
  // lambda = 2 mu / h^2 sees that velocity as 2 M dv / h. Newton's
  // tolerances do not move it (1e-13 on both steps: the same). One step
  // measured: 2e-12 to 6e-11 of the largest at these steps (every step: up
  // to 4.3e-10, test_api_reactions). The toggle parallelogram passes
  // a configuration where its loop's rows turn dependent: its multipliers
  // are ill-conditioned there (1e-5 apart along the runs), compared one step only.
  const double torque_size = std::max(c.torque_size, c.force_size * c.size);
  // The 200-rod chain misses it: 1.5e-9 (the recovery from the leaves up
  // accumulates 200 joints' forces).
  const double one_step = model.find("N200") != std::string::npos ? 1e-8 : 1e-9;
  EXPECT_LE(c.step_force, one_step * c.force_size) << "reaction forces, one step";
  EXPECT_LE(c.step_torque, one_step * torque_size) << "reaction torques, one step";
  // The 200-rod chain's light rods carry more of that noise.
  const double along = model.find("chain_N") != std::string::npos ? 1e-7 : 1e-8;
  if (model.find("toggle") == std::string::npos) {
    EXPECT_LE(c.force, along * c.force_size) << "reaction forces, along the runs";
    EXPECT_LE(c.torque, along * torque_size) << "reaction torques, along the runs";
  }
  std::printf(
      "%s: |dq| %.2e (size %.2f), |dv| %.2e, dE %.2e (augmented %.2e, apart %.2e), "
      "|g| %.2e, reactions %.2e / %.2e N, %.2e / %.2e N m (one step: %.2e N, %.2e N m), "
      "iterations %ld / %ld\n",
      model.c_str(), c.q, c.size, c.v, c.energy_reduced, c.energy_augmented, c.energy, c.g, c.force,
      c.force_size, c.torque, c.torque_size, c.step_force, c.step_torque, c.iterations_reduced,
      c.iterations_augmented);
}

TEST_P(ReducedMatchesAugmented, OverOneSecond) { expect_match(GetParam()); }
TEST_P(ReducedMatchesAugmentedLong, OverATenthOfASecond) {
  expect_match(GetParam(), long_steps(GetParam()));
}

std::string test_name(const ::testing::TestParamInfo<std::string>& p) {
  std::string s = p.param;
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(
    Models, ReducedMatchesAugmented,
    ::testing::Values("S1_pendulum.yaml", "S2_double_pendulum.yaml", "S3_chain_N10.yaml",
                      "S4_fourbar.yaml", "S4_fourbar_urdf.yaml", "bowl.yaml", "bowl_elliptic.yaml",
                      "bowl_rigid_body.yaml", "bricard.yaml",
                      "double_pendulum_by_joint_angles.yaml", "heavy_top.yaml",
                      "joint_gallery.yaml", "screw_jack.yaml", "slider_crank.yaml",
                      "spatial_fourbar.yaml", "spring_mass_damper_chain.yaml", "t_handle.yaml",
                      "ur5_with_additions.yaml", "panda_dampers.yaml", "urdf/ur5_robot.urdf",
                      "urdf/panda.urdf", "urdf/double_pendulum.urdf", "urdf/fourbar_tree.urdf",
                      "hard_cases/toggle_parallelogram.yaml", "hard_cases/sleeping_top.yaml",
                      "hard_cases/mass_ratio_chain.yaml", "hard_cases/stiff_spring_chain.yaml",
                      "visual_primitives.yaml"),
    test_name);
INSTANTIATE_TEST_SUITE_P(Models, ReducedMatchesAugmentedLong,
                         ::testing::Values("S3_chain_N50.yaml", "S3_chain_N200.yaml"), test_name);

// Along the tree (tree_recursion.hpp) against the dense path: the same
// Newton matrix and residual (to round-off) at a step's start, and the same
// steps. A chain, a branched tree (the Panda's fingers on its hand, with
// joint dampers: couplings of parent and child), loops (cut rows: the
// four-bar, the slider-crank), particles coupled across the tree by springs
// (the border), the exact Jacobian's eliminated-row Hessians.
struct TreeCase {
  const char* file;
  bool exact_jacobian;
};
class ReducedTree : public ::testing::TestWithParam<TreeCase> {};

TEST_P(ReducedTree, EqualsTheDensePath) {
  const TreeCase tc = GetParam();
  const Model m = bilateral_model(std::string(HAMILTON_MODELS_DIR) + "/" + tc.file);
  ReducedOptions dense_o, tree_o;
  dense_o.recursive = false;
  tree_o.recursive_minimum = 0;
  dense_o.exact_jacobian = tree_o.exact_jacobian = tc.exact_jacobian;
  ReducedScheme dense(m.system, dense_o), tree(m.system, tree_o);
  dense.initialize(m.initial.state);
  tree.initialize(m.initial.state);
  ASSERT_FALSE(dense.along_tree());
  ASSERT_TRUE(tree.along_tree()) << tree.description();
  EXPECT_NE(tree.description().find("along the tree"), std::string::npos);
  // The Newton matrix at a point off the solution (the predictor's base plus
  // random increments and multipliers).
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1e-3, 1e-3);
  Vector y(dense.unknown_count());
  for (Index i = 0; i < y.size(); ++i) y[i] = u(rng);
  Matrix Jd, Jt;
  Vector Rd, Rt;
  dense.newton_matrix(1e-3, y, Jd, Rd);
  tree.newton_matrix(1e-3, y, Jt, Rt);
  const double Jscale = Jd.cwiseAbs().maxCoeff();
  EXPECT_LE((Jt - Jd).cwiseAbs().maxCoeff(), 1e-12 * Jscale) << "Newton matrix";
  EXPECT_LE((Rt - Rd).cwiseAbs().maxCoeff(), 1e-12 * Rd.cwiseAbs().maxCoeff()) << "residual";
  dense.initialize(m.initial.state);
  tree.initialize(m.initial.state);
  double dq = 0.0, size = 0.0;
  long it_dense = 0, it_tree = 0;
  for (int k = 0; k < 200; ++k) {
    const StepReport a = dense.advance(1e-3), b = tree.advance(1e-3);
    ASSERT_TRUE(a.ok() && b.ok()) << "step " << k << ": " << a.reason << " / " << b.reason;
    it_dense += a.newton_iterations;
    it_tree += b.newton_iterations;
    size = std::max(size, dense.state().q.cwiseAbs().maxCoeff());
    dq = std::max(dq, (dense.state().q - tree.state().q).cwiseAbs().maxCoeff());
  }
  std::printf("%s: |dq| %.2e of %.2f, iterations dense %ld, tree %ld\n", tc.file, dq, size,
              it_dense, it_tree);
  EXPECT_LE(dq, 1e-12 * size);
}

INSTANTIATE_TEST_SUITE_P(
    Models, ReducedTree,
    ::testing::Values(TreeCase{"S3_chain_N10.yaml", false}, TreeCase{"panda_dampers.yaml", false},
                      TreeCase{"urdf/ur5_robot.urdf", true}, TreeCase{"S4_fourbar.yaml", false},
                      TreeCase{"S4_fourbar.yaml", true}, TreeCase{"slider_crank.yaml", false},
                      TreeCase{"spring_mass_damper_chain.yaml", false},
                      TreeCase{"joint_gallery.yaml", false}),
    [](const ::testing::TestParamInfo<TreeCase>& p) {
      std::string s = std::string(p.param.file) + (p.param.exact_jacobian ? "_exact" : "");
      for (char& ch : s)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return s;
    });

// Newton on the reduced rows with the dP/dq terms dropped (K alone): it
// converges, but more slowly, and its polish leaves the step short of
// round-off, so the energy drifts (docs/theory.md, reduced unknowns: Newton).
// The pendulum's steps end after one chord step with either matrix (its
// residual then settled at one eps): as many solves, not more.
TEST(ReducedNewton, DroppedTermsCostIterationsAndExactness) {
  long exact_total = 0, dropped_total = 0;
  for (const char* file : {"/S1_pendulum.yaml", "/S2_double_pendulum.yaml", "/S4_fourbar.yaml"}) {
    const std::string path = std::string(HAMILTON_MODELS_DIR) + file;
    const Compared exact = compare(path, 1000, 1e-3, true);
    const Compared dropped = compare(path, 1000, 1e-3, false);
    std::printf("%s: iterations exact %ld, dropped %ld; dE exact %.2e, dropped %.2e\n", file,
                exact.iterations_reduced, dropped.iterations_reduced, exact.energy_reduced,
                dropped.energy_reduced);
    EXPECT_LE(exact.iterations_reduced, dropped.iterations_reduced) << file;
    EXPECT_LE(exact.energy_reduced, 1e-13) << file;
    exact_total += exact.iterations_reduced;
    dropped_total += dropped.iterations_reduced;
  }
  EXPECT_LT(exact_total, dropped_total);
}

// The 50-rod chain, released horizontal, whips within its first second: on
// the reduced step along the tree, its energy must stay at round-off as the
// augmented step's does (max |dE| 3.8e-14 of E_s here). The energy change of
// a step is the work of the reduced rows' residual left at its end, and a
// root joint's row sums the terms of every body below it: Newton's polish
// (one chord step, contracting the residual by 0.1-0.2 without the dP/dq
// terms) left it at several eps of those sums, which walked the energy to
// 3.7e-12 of E_s; polished to the residual's floor it stays below 1e-13.
TEST(ReducedEnergy, LongChainConservesEnergyToRoundOff) {
  const Model m = load_model(std::string(HAMILTON_MODELS_DIR) + "/S3_chain_N50.yaml");
  const System& sys = m.system;
  ReducedScheme reduced(sys, ReducedOptions{});
  reduced.initialize(m.initial.state);
  ASSERT_TRUE(reduced.along_tree());
  const double E0 = sys.energy(m.initial.state.q, m.initial.state.v);
  const double scale = m.simulation.energy_scale;
  ASSERT_GT(scale, 0.0);
  double worst = 0.0;
  for (int k = 0; k < 400; ++k) {  // 1 s of 2.5 ms steps
    const StepReport r = reduced.advance(2.5e-3);
    ASSERT_TRUE(r.ok()) << "step " << k << ": " << r.reason;
    const State& s = reduced.state();
    worst = std::max(worst, std::abs(sys.energy(s.q, s.v) - E0) / scale);
  }
  std::printf("50-rod chain, reduced, dt 2.5 ms: max |dE| %.2e of E_s\n", worst);
  EXPECT_LE(worst, 3e-13);
}

// A robot at rest without gravity: every term of the step is round-off.
TEST(ReducedNewton, AtRestWithoutGravity) {
  const Model m =
      load_yaml_model_from_string("include:\n  urdf: urdf/ur5_robot.urdf\n  gravity: false\n",
                                  std::string(HAMILTON_MODELS_DIR) + "/inline.yaml");
  for (bool exact : {false, true}) {
    ReducedOptions ro;
    ro.exact_jacobian = exact;
    ReducedScheme reduced(m.system, ro);
    reduced.initialize(m.initial.state);
    for (int k = 0; k < 100; ++k) {
      const StepReport r = reduced.advance(1e-3);
      ASSERT_TRUE(r.ok()) << "exact " << exact << ", step " << k << ": " << r.reason;
    }
    EXPECT_LT((reduced.state().q - m.initial.state.q).cwiseAbs().maxCoeff(), 1e-14);
  }
}

// A bob on a string whose path starts at the world origin: the cut row's
// convergence scale counts its constants (sum |G q| alone vanishes there).
// Independent expectation: the same pendulum hung 1 m higher moves the
// same, shifted, with energy and constraint exact in both.
TEST(ReducedNewton, PendulumThroughTheWorldOrigin) {
  auto run = [](int z) {
    const std::string text =
        "bodies:\n  - {name: bob, type: particle, mass: 1.0, position: [0, 0, " +
        std::to_string(z) +
        "], velocity: [1, 0, 0]}\njoints:\n  - {name: string, type: distance, " +
        "bodies: [world, bob], point_A: [0, 0, " + std::to_string(z + 1) +
        "], length: 1.0}\neffects:\n  - {type: gravity, acceleration: [0, 0, -9.81]}\n";
    const Model m =
        load_yaml_model_from_string(text, std::string(HAMILTON_MODELS_DIR) + "/inline.yaml");
    ReducedScheme reduced(m.system, ReducedOptions{});
    reduced.initialize(m.initial.state);
    const double E0 = m.system.energy(m.initial.state.q, m.initial.state.v);
    double dE = 0.0, g_max = 0.0;
    Vector g(m.system.constraint_count());
    // Through the origin at t = 0 and back at t = 1.009 s (2e-5 m from it).
    for (int k = 0; k < 1200; ++k) {
      const StepReport r = reduced.advance(1e-3);
      EXPECT_TRUE(r.ok()) << "z " << z << ", step " << k << ": " << r.reason;
      if (!r.ok()) break;
      const State& s = reduced.state();
      dE = std::max(dE, std::abs(m.system.energy(s.q, s.v) - E0) / std::max(1.0, std::abs(E0)));
      m.system.constraints(s.q, s.t, g);
      g_max = std::max(g_max, g.cwiseAbs().maxCoeff());
    }
    EXPECT_LE(dE, 1e-13) << "z " << z;
    EXPECT_LE(g_max, 1e-14) << "z " << z;
    return reduced.state().q;
  };
  const Vector at_origin = run(0);
  Vector shifted = run(1);
  shifted[2] -= 1.0;
  EXPECT_LE((at_origin - shifted).cwiseAbs().maxCoeff(), 1e-9);
}

}  // namespace
}  // namespace hamilton

namespace hamilton {
namespace {

// The reduced step's Newton policy (ReducedOptions: the polish left out
// where the last step settled the residual, the factorization carried
// across steps of equal size) against full Newton (a fresh Jacobian every
// iteration, every solve polished): the same steps, invariants (energy
// balance, constraints) at round-off.
struct PolicyRun {
  double size = 0, dE = 0, g = 0;
  long iterations = 0, jacobians = 0, steps = 0;
  std::vector<Vector> q;
};

PolicyRun run_policy(const Model& m, const ReducedOptions& o, int steps, double h) {
  ReducedScheme s(m.system, o);
  s.initialize(m.initial.state);
  const double E0 = m.system.energy(m.initial.state.q, m.initial.state.v);
  const double scale = m.simulation.energy_scale > 0 ? m.simulation.energy_scale : std::abs(E0);
  Vector g(m.system.constraint_count());
  PolicyRun r;
  for (int k = 0; k < steps; ++k) {
    const StepReport rep = s.advance(h);
    EXPECT_TRUE(rep.ok()) << "step " << k << ": " << rep.reason;
    if (!rep.ok()) break;
    r.iterations += rep.newton_iterations;
    const State& st = s.state();
    r.q.push_back(st.q);
    r.size = std::max(r.size, st.q.cwiseAbs().maxCoeff());
    // The balance: energy lost to the dampers (the Panda's) is booked.
    const EnergyAccount& w = *s.energy_account();
    const double balance = m.system.energy(st.q, st.v) - E0 + w.dissipated - w.supplied;
    r.dE = std::max(r.dE, std::abs(balance) / scale);
    m.system.constraints(st.q, st.t, g);
    if (g.size() > 0) r.g = std::max(r.g, g.cwiseAbs().maxCoeff());
  }
  r.jacobians = s.newton_profile().jacobian_evaluations;
  r.steps = s.internal_steps();
  return r;
}

ReducedOptions full_newton() {
  ReducedOptions o;
  o.newton.reuse_rate = 0.0;  // a fresh Jacobian at every iterate
  o.skip_settled_polish = false;
  o.carry_factorization = false;
  return o;
}

TEST(ReducedNewtonPolicy, SameStepsAsFullNewton) {
  for (const char* file : {"/S1_pendulum.yaml", "/S2_double_pendulum.yaml", "/S4_fourbar.yaml",
                           "/S3_chain_N10.yaml", "/urdf/ur5_robot.urdf", "/urdf/panda.urdf"}) {
    const Model m = bilateral_model(std::string(HAMILTON_MODELS_DIR) + file);
    const PolicyRun full = run_policy(m, full_newton(), 300, 1e-3);
    const PolicyRun policy = run_policy(m, ReducedOptions{}, 300, 1e-3);
    ASSERT_EQ(full.q.size(), policy.q.size()) << file;
    double dq = 0.0;
    for (std::size_t k = 0; k < full.q.size(); ++k)
      dq = std::max(dq, (full.q[k] - policy.q[k]).cwiseAbs().maxCoeff());
    std::printf(
        "%s: |dq| %.2e of %.2f; dE %.2e / %.2e, |g| %.2e / %.2e; per step: solves %.2f / "
        "%.2f, Jacobians %.3f / %.3f (full / policy)\n",
        file, dq, full.size, full.dE, policy.dE, full.g, policy.g,
        double(full.iterations) / double(full.steps),
        double(policy.iterations) / double(policy.steps),
        double(full.jacobians) / double(full.steps),
        double(policy.jacobians) / double(policy.steps));
    EXPECT_LE(dq, 1e-12 * full.size) << file;
    EXPECT_LE(policy.dE, 1e-13) << file;
    EXPECT_LE(policy.g, 1e-14) << file;
    EXPECT_LT(policy.iterations, full.iterations) << file;
    EXPECT_LT(policy.jacobians, full.jacobians) << file;
  }
}

// The pendulum's matrix carries from step to step (its first chord step
// shrinks the residual as a fresh matrix's does): no Jacobian after the
// first step. Steps that change size (and sign), as a composed step's
// sub-steps do, carry nothing.
TEST(ReducedNewtonPolicy, CarriedOnlyAtEqualStepSize) {
  const Model m = bilateral_model(std::string(HAMILTON_MODELS_DIR) + "/S1_pendulum.yaml");
  const PolicyRun equal = run_policy(m, ReducedOptions{}, 500, 1e-3);
  EXPECT_LE(equal.jacobians, 2) << "of " << equal.steps << " steps";
  ReducedScheme s(m.system, ReducedOptions{});
  s.initialize(m.initial.state);
  for (int k = 0; k < 100; ++k)
    for (double h : {1e-3, -0.7e-3}) ASSERT_TRUE(s.advance(h).ok());
  EXPECT_EQ(s.newton_profile().jacobian_evaluations, 200);
}

// Steps that end on grid times (t0 + k dt - t, as a run's stepper takes
// them) differ from dt in their last bits, and at least one of 500 does
// (checked): they carry as steps of exactly dt do.
TEST(ReducedNewtonPolicy, GridStepsCarryAsEqualStepsDo) {
  const Model m = bilateral_model(std::string(HAMILTON_MODELS_DIR) + "/S1_pendulum.yaml");
  ReducedScheme s(m.system, ReducedOptions{});
  s.initialize(m.initial.state);
  const double t0 = s.state().t, dt = 1e-3;
  int unequal = 0;
  for (int k = 1; k <= 500; ++k) {
    const double h = (t0 + k * dt) - s.state().t;
    if (h != dt) ++unequal;
    ASSERT_TRUE(s.advance(h).ok()) << "step " << k;
  }
  ASSERT_GT(unequal, 0);
  EXPECT_LE(s.newton_profile().jacobian_evaluations, 2) << unequal << " steps of 500 not dt";
}

// A carried matrix that fails the step (here: not allowed to refresh, and
// too few iterations for its chord steps) is retried from the predictor with
// a fresh one: every step passes, with the steps of full Newton.
TEST(ReducedNewtonPolicy, FailedCarriedMatrixRetriedFresh) {
  const Model m = bilateral_model(std::string(HAMILTON_MODELS_DIR) + "/S2_double_pendulum.yaml");
  ReducedOptions o;
  o.newton.reuse_jacobian = true;
  o.newton.reuse_rate = 1e9;
  o.newton.max_iterations = 3;
  const PolicyRun stale = run_policy(m, o, 200, 1e-3);
  const PolicyRun full = run_policy(m, full_newton(), 200, 1e-3);
  ASSERT_EQ(stale.q.size(), 200u);
  double dq = 0.0;
  for (std::size_t k = 0; k < full.q.size(); ++k)
    dq = std::max(dq, (full.q[k] - stale.q[k]).cwiseAbs().maxCoeff());
  EXPECT_LE(dq, 1e-12 * full.size);
  // More linear solves than one solve may take: the failed tries count.
  EXPECT_GT(stale.iterations, 3 * 200);
}

}  // namespace
}  // namespace hamilton
