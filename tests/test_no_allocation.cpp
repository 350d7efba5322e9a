// No heap allocation inside a step: this test binary replaces malloc (which
// operator new and Eigen both use) with a counting wrapper around glibc's,
// and stepping must not add to the count. Sanitizer builds intercept malloc
// themselves, so there the test is skipped.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "bowl_system.hpp"
#include "hamilton/composed_scheme.hpp"
#include "hamilton/coulomb_friction.hpp"
#include "hamilton/hamilton_scheme.hpp"
#include "hamilton/reduced_scheme.hpp"
#include "model/load_model.hpp"
#include "schemes/implicit_scheme.hpp"
#include "support/bilateral_model.hpp"
#include "support/counting_malloc.hpp"

namespace hamilton {
namespace {

// The steps run in every build (sanitizers then check them); the count is
// 0 where malloc cannot be counted.
long allocations_during_steps(Scheme& scheme, const State& s0, double h, int steps) {
  scheme.initialize(s0);
  scheme.advance(h);  // first step outside the count: nothing lazy should remain after it
  const long before = g_allocations.load();
  for (int k = 0; k < steps; ++k) EXPECT_TRUE(scheme.advance(h).ok());
  return kCountingMalloc ? g_allocations.load() - before : 0;
}

TEST(NoAllocation, TheCounterSeesEigenAndNew) {
  if (!kCountingMalloc) GTEST_SKIP() << "sanitizer build intercepts malloc";
  const long before = g_allocations.load();
  Vector v = Vector::Ones(100);
  auto p = std::make_unique<int>(3);
  EXPECT_GE(g_allocations.load() - before, 2);
  EXPECT_EQ(v.size() + *p, 103);
}

TEST(NoAllocation, EndpointAndMidpointSteps) {
  for (double drag : {0.0, 0.3}) {
    auto bowl = testing::make_bowl(0.5, 0.3, drag);
    for (auto placement : {ConstraintPlacement::EndPoint, ConstraintPlacement::MidPoint}) {
      HamiltonOptions o;
      o.placement = placement;
      HamiltonScheme scheme(bowl.system, o);
      EXPECT_EQ(allocations_during_steps(scheme, bowl.initial, 1e-3, 500), 0)
          << "placement " << int(placement) << " drag " << drag;
    }
  }
}

// The sparse path (KLU) refactorizes with the pivots of its first
// factorization, in the memory of that factorization.
TEST(NoAllocation, SparsePathSteps) {
  auto bowl = testing::make_bowl();
  HamiltonOptions o;
  o.newton.linear_solver = LinearSolver::Klu;  // force the sparse LU on a small system
  HamiltonScheme scheme(bowl.system, o);
  EXPECT_EQ(allocations_during_steps(scheme, bowl.initial, 1e-3, 200), 0);
  EXPECT_EQ(scheme.storage(), Storage::Sparse);
}

// The block factorization works in the blocks it allocated at set-up.
TEST(NoAllocation, BlockPathSteps) {
  auto bowl = testing::make_bowl();
  HamiltonOptions o;
  o.newton.linear_solver = LinearSolver::Block;
  HamiltonScheme scheme(bowl.system, o);
  EXPECT_EQ(allocations_during_steps(scheme, bowl.initial, 1e-3, 200), 0);
  EXPECT_EQ(scheme.storage(), Storage::Block);
}

// Modified Newton (reused factorizations, with refactorization when it
// slows), dense and sparse, and Newton's optional timers.
TEST(NoAllocation, ModifiedNewtonSteps) {
  auto bowl = testing::make_bowl();
  for (LinearSolver solver : {LinearSolver::Dense, LinearSolver::Klu, LinearSolver::Block}) {
    HamiltonOptions o;
    o.newton.linear_solver = solver;
    o.newton.reuse_jacobian = true;
    o.newton.profile = true;
    HamiltonScheme scheme(bowl.system, o);
    EXPECT_EQ(allocations_during_steps(scheme, bowl.initial, 1e-3, 500), 0) << int(solver);
    EXPECT_LT(scheme.newton_profile().factorizations, scheme.newton_profile().solves / 2);
  }
}

TEST(NoAllocation, ImplicitSteps) {
  auto bowl = testing::make_bowl();
  ImplicitScheme scheme(bowl.system, NewtonOptions{});
  EXPECT_EQ(allocations_during_steps(scheme, bowl.initial, 1e-3, 500), 0);
}

}  // namespace
}  // namespace hamilton

namespace hamilton {
namespace {

// The reduced step, dense and along the tree (a tree with a cut loop: the
// four-bar; a tree: the UR5; the bowl's free particle with its surface row;
// the spring chain's particles, coupled across the tree: the border; the
// pendulum, whose factorization carries from step to step).
TEST(NoAllocation, ReducedSteps) {
  for (const char* file :
       {"/S4_fourbar.yaml", "/urdf/ur5_robot.urdf", "/bowl.yaml", "/spring_mass_damper_chain.yaml",
        "/panda_dampers.yaml", "/S1_pendulum.yaml"}) {
    Model m = bilateral_model(std::string(HAMILTON_MODELS_DIR) + file);
    for (bool multipliers : {false, true})
      for (bool tree : {false, true}) {
        ReducedOptions o;
        o.recover_multipliers = multipliers;
        o.recursive = tree;
        o.recursive_minimum = 0;
        o.exact_jacobian = tree && multipliers;
        ReducedScheme scheme(m.system, o);
        EXPECT_EQ(allocations_during_steps(scheme, m.initial.state, 1e-3, 200), 0)
            << file << (multipliers ? " with multipliers" : "") << (tree ? " along the tree" : "");
        EXPECT_EQ(scheme.along_tree(), tree) << file;
      }
  }
}

// Composed steps (composed_scheme.hpp) of the augmented and the reduced
// step, their predictors corrected per sub-step (stage_corrections.hpp).
TEST(NoAllocation, ComposedSteps) {
  for (const char* file : {"/bowl.yaml", "/S4_fourbar.yaml", "/urdf/ur5_robot.urdf"})
    for (const int order : {4, 6})
      for (const bool reduced : {false, true}) {
        Model m = bilateral_model(std::string(HAMILTON_MODELS_DIR) + file);
        std::unique_ptr<EndpointStep> step;
        if (reduced)
          step = std::make_unique<ReducedScheme>(m.system, ReducedOptions{});
        else
          step = std::make_unique<HamiltonScheme>(m.system, HamiltonOptions{});
        ComposedScheme scheme(std::move(step), composition_for_order(order));
        EXPECT_EQ(allocations_during_steps(scheme, m.initial.state, 1e-2, 50), 0)
            << file << " order " << order << (reduced ? " reduced" : " augmented");
      }
}

// The reduced step's retry with a fresh matrix where a carried one failed
// (never refreshed, too few iterations for its chord steps).
TEST(NoAllocation, ReducedStepRetriedFresh) {
  Model m = bilateral_model(std::string(HAMILTON_MODELS_DIR) + "/S2_double_pendulum.yaml");
  for (bool tree : {false, true}) {
    ReducedOptions o;
    o.recursive = tree;
    o.recursive_minimum = 0;
    o.newton.reuse_jacobian = true;
    o.newton.reuse_rate = 1e9;
    o.newton.max_iterations = 3;
    ReducedScheme scheme(m.system, o);
    EXPECT_EQ(allocations_during_steps(scheme, m.initial.state, 1e-3, 200), 0) << tree;
    EXPECT_GT(scheme.newton_profile().solves, 3 * 200) << "the failed tries";
  }
}

// The endpoint step with contact rows in a fixed mode (the gap active, the
// tangents held): a sphere rolling on a plane and in the bowl (its gap a
// Newton solve for the closest point, its slip rows turning with the
// normal). The contact scheme's active-set logic around the step is not
// counted: it switches modes, which it does between steps.
TEST(NoAllocation, RollingContactSteps) {
  for (const char* file : {"/rolling_sphere.yaml", "/sphere_in_bowl.yaml"}) {
    const Model m = load_model(std::string(HAMILTON_MODELS_DIR) + file);
    HamiltonScheme scheme(m.system, HamiltonOptions{});
    scheme.initialize(m.initial.state);
    scheme.set_unilateral_mode(0, UnilateralMode::Active);
    for (int r = 1; r <= 2; ++r) scheme.set_unilateral_mode(r, UnilateralMode::Held);
    scheme.advance(1e-3);
    const long before = g_allocations.load();
    for (int k = 0; k < 200; ++k) EXPECT_TRUE(scheme.advance(1e-3).ok()) << file;
    EXPECT_EQ(kCountingMalloc ? g_allocations.load() - before : 0, 0) << file;
  }
}

}  // namespace
}  // namespace hamilton
