// The chain generator builds the model that scripts/make_chain.py writes:
// the generated 10-link chain must step exactly like models/S3_chain_N10.yaml.

#include <gtest/gtest.h>

#include "hamilton/errors.hpp"
#include "hamilton/hamilton_scheme.hpp"
#include "model/chain_model.hpp"
#include "model/load_model.hpp"

namespace hamilton {
namespace {

TEST(ChainModel, TenLinksStepLikeTheSceneFile) {
  const Model file = load_model(std::string(HAMILTON_MODELS_DIR) + "/S3_chain_N10.yaml");
  const Model made = make_chain_model(10);
  ASSERT_EQ(made.system.coordinate_count(), file.system.coordinate_count());
  ASSERT_EQ(made.system.constraint_count(), file.system.constraint_count());
  EXPECT_EQ(made.system.coordinate_names(), file.system.coordinate_names());
  EXPECT_EQ((made.system.mass_matrix() - file.system.mass_matrix()).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(made.simulation.dt, file.simulation.dt);
  EXPECT_EQ(made.simulation.duration, file.simulation.duration);
  EXPECT_NEAR(made.simulation.energy_scale, file.simulation.energy_scale, 1e-15);
  EXPECT_LT((made.initial.state.q - file.initial.state.q).cwiseAbs().maxCoeff(), 1e-16);

  HamiltonScheme a(made.system, {}), b(file.system, {});
  a.initialize(made.initial.state);
  b.initialize(file.initial.state);
  double worst = 0.0;
  for (int k = 0; k < 300; ++k) {  // 0.3 s: the chain has folded well away from straight
    ASSERT_TRUE(a.advance(made.simulation.dt).ok());
    ASSERT_TRUE(b.advance(file.simulation.dt).ok());
    worst = std::max(worst, (a.state().q - b.state().q).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-13);
  // The motion is not trivial: the free end has fallen.
  EXPECT_LT(a.state().q[12 * 9 + 2], -0.05);
}

TEST(ChainModel, RefusesAnEmptyChain) { EXPECT_THROW(make_chain_model(0), ModelError); }

}  // namespace
}  // namespace hamilton
