// Dependent constraint rows are found at set-up, named, and left out of the
// step; the simulation then runs with the properties of the independent set.

#include <gtest/gtest.h>

#include "bowl_system.hpp"
#include "hamilton/hamilton_scheme.hpp"
#include "hamilton/redundancy.hpp"
#include "hamilton/simulator.hpp"

namespace hamilton {
namespace {

// The bowl with its surface constraint declared twice: row 1 repeats row 0.
testing::Bowl doubly_constrained_bowl() {
  testing::Bowl bowl;
  auto& p = bowl.system.emplace_body<Particle>("particle", 1.0);
  for (const char* name : {"bowl", "bowl_again"})
    bowl.system.add_constraint(std::make_unique<PointOnSurface>(
        name, p, Vector3::Zero(), std::make_shared<Paraboloid>(0.5, 0.5)));
  bowl.system.add_potential(std::make_unique<Gravity>("gravity", std::vector<const Body*>{&p},
                                                      Vector3(0, 0, -testing::kPaperGravity)));
  bowl.system.finalize();
  bowl.initial.q = Vector3(1, 0, 0.5);
  bowl.initial.v = Vector3(0, 0.2, 0);
  bowl.initial.lambda = Vector::Zero(2);
  return bowl;
}

TEST(Redundancy, TreeIsNotFactorised) {
  auto bowl = testing::make_bowl();
  const RedundancyReport r = find_redundant_rows(bowl.system, bowl.initial);
  EXPECT_FALSE(r.checked);
  EXPECT_TRUE(r.dependent_rows.empty());
}

TEST(Redundancy, RepeatedRowIsFoundAndNamed) {
  auto bowl = doubly_constrained_bowl();
  const RedundancyReport r = find_redundant_rows(bowl.system, bowl.initial);
  ASSERT_TRUE(r.checked);
  EXPECT_EQ(r.rank, 1);
  ASSERT_EQ(r.dependent_rows, std::vector<int>{1});
  EXPECT_EQ(r.dependent[0].component, "bowl_again");  // the later declaration is dropped
}

TEST(Redundancy, SimulationRunsWithTheDependentRowDropped) {
  auto twice = doubly_constrained_bowl();
  auto once = testing::make_bowl();
  HamiltonScheme a(twice.system, HamiltonOptions{});
  HamiltonScheme b(once.system, HamiltonOptions{});
  RunOptions o;
  o.dt = 1e-3;
  o.duration = 2.0;
  const RunSummary sa = simulate(twice.system, a, twice.initial, o);
  const RunSummary sb = simulate(once.system, b, once.initial, o);
  ASSERT_TRUE(sa.completed);
  EXPECT_EQ(a.unknown_count(), 4);
  EXPECT_LT(sa.energy.max_abs, 1e-12);
  EXPECT_LT(sa.position.max_abs, 1e-13);  // the dropped row holds too: it is the same
  EXPECT_LT((a.state().q - b.state().q).norm(), 1e-13);
}

TEST(Redundancy, KeptInTheNewtonMatrixItIsSingular) {
  auto bowl = doubly_constrained_bowl();
  HamiltonOptions o;
  o.drop_redundant_rows = false;
  HamiltonScheme scheme(bowl.system, o);
  scheme.initialize(bowl.initial);
  const StepReport r = scheme.advance(1e-3);
  EXPECT_EQ(r.status, StepStatus::Singular);
  EXPECT_FALSE(r.reason.empty());
}

}  // namespace
}  // namespace hamilton
