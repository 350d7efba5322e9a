// The mechanism models of models/ that are not benchmark scenes, each run
// for 10^4 steps of the endpoint scheme against what it must show (issue 3):
// conservative ones keep energy to < 1e-11 of their stated scale, joint rows
// < 1e-12 and director rows < 1e-13; damped ones never gain energy and lose
// exactly the dampers' discrete work per step.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "hamilton/hamilton_scheme.hpp"
#include "hamilton/simulator.hpp"
#include "model/yaml_loader.hpp"
#include "support/energy_balance.hpp"

namespace hamilton {
namespace {

struct ModelRun {
  Model model;
  RunSummary summary;
  testing::Balance balance;
};

void run_model(const std::string& file, long steps, ModelRun& out) {
  out.model = load_yaml_model(std::string(HAMILTON_MODELS_DIR) + "/" + file);
  HamiltonScheme scheme(out.model.system, HamiltonOptions{});
  RunOptions o;
  o.dt = out.model.simulation.dt;
  o.duration = o.dt * double(steps);
  o.energy_scale = out.model.simulation.energy_scale;
  out.summary = simulate(out.model.system, scheme, out.model.initial.state, o, &out.balance);
}

void report(const char* name, const ModelRun& r) {
  std::printf(
      "[ measured ] %s, %ld steps: max |dE|/E_s %.2e, worst |dE - W|/E_s %.2e, joint rows %.2e, "
      "director rows %.2e, Newton %.2f solves/step\n",
      name, r.summary.steps, r.summary.energy.max_abs,
      r.balance.worst_balance / r.summary.energy_scale, r.balance.joint_max, r.balance.director_max,
      double(r.summary.newton_iterations_total) / double(r.summary.steps));
}

TEST(MechanismModels, SpatialFourBarKeepsEnergyAndItsLoop) {
  ModelRun r;
  run_model("spatial_fourbar.yaml", 10000, r);
  ASSERT_TRUE(r.summary.completed) << (r.summary.failure ? r.summary.failure->reason : "");
  EXPECT_FALSE(r.model.consistency.moved_given_values());  // the file's state is consistent
  EXPECT_LT(r.summary.energy.max_abs, 1e-11);
  EXPECT_LT(r.balance.joint_max, 1e-12);
  EXPECT_LT(r.balance.director_max, 1e-13);
  report("spatial four-bar (RSSR)", r);
}

TEST(MechanismModels, TopInTheBowlKeepsEnergyAndTheSurface) {
  ModelRun r;
  run_model("bowl_rigid_body.yaml", 10000, r);
  ASSERT_TRUE(r.summary.completed) << (r.summary.failure ? r.summary.failure->reason : "");
  EXPECT_LT(r.summary.energy.max_abs, 1e-11);
  EXPECT_LT(r.balance.joint_max, 1e-12);
  EXPECT_LT(r.balance.director_max, 1e-13);
  report("top in the bowl", r);
}

TEST(MechanismModels, SpringMassDamperChainLosesExactlyTheDamperWork) {
  ModelRun r;
  run_model("spring_mass_damper_chain.yaml", 10000, r);
  ASSERT_TRUE(r.summary.completed);
  EXPECT_EQ(r.model.system.forces().size(), 4u);  // one damper per spring entry
  EXPECT_LE(r.balance.max_increase, 0.0);
  EXPECT_LT(r.balance.worst_balance / r.summary.energy_scale, 1e-12);
  EXPECT_LT(r.balance.total_work, -0.1 * r.summary.energy_scale);  // it did damp
  report("spring-mass-damper chain", r);
}

}  // namespace
}  // namespace hamilton
