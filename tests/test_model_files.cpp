// The mechanism models of models/ that are not benchmark scenes, each run
// for 10^4 steps of the endpoint scheme against what it must show (issue 3):
// conservative ones keep energy to < 1e-11 of their stated scale, joint rows
// < 1e-12 and director rows < 1e-13; damped ones never gain energy and lose
// exactly the dampers' discrete work per step.

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "hamilton/errors.hpp"
#include "hamilton/hamilton_scheme.hpp"
#include "hamilton/simulator.hpp"
#include "model/yaml_loader.hpp"
#include "schemes/scheme_factory.hpp"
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

// S4 closed by a spatial revolute has 3 dependent rows. The endpoint scheme
// drops them; the ODE and DAE baselines cannot, and refuse with the rows named.
TEST(MechanismModels, BaselinesRefuseDependentRowsAndNameThem) {
  std::ifstream in(std::string(HAMILTON_MODELS_DIR) + "/S4_fourbar.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::string closing = "type: in_plane_revolute";
  ASSERT_NE(yaml.find(closing), std::string::npos);
  yaml.replace(yaml.find(closing), closing.size(), "type: revolute");
  const Model m = load_yaml_model_from_string(yaml, "fourbar_spatial.yaml");
  for (const char* name : {"cvode", "ida"}) {
    SchemeSpec spec;
    spec.name = name;
    auto scheme = make_scheme(m.system, spec);
    try {
      scheme->initialize(m.initial.state);
      ADD_FAILURE() << name << " accepted dependent rows";
    } catch (const ModelError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("rank 71 of 74"), std::string::npos) << what;
      EXPECT_NE(what.find("dependent rows: 'C' (revolute position, world y), 'C' (revolute axis, "
                          "z_A . x_B), 'C' (revolute axis, z_A . y_B)"),
                std::string::npos)
          << what;
    }
  }
  auto endpoint = make_scheme(m.system, SchemeSpec{});
  endpoint->initialize(m.initial.state);
  EXPECT_TRUE(endpoint->advance(1e-3).ok());
}

}  // namespace
}  // namespace hamilton
