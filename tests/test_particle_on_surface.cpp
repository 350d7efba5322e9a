// The capability "one body's point on a surface" (hamilton/particle_on_surface.hpp)
// that the bowl-only baselines ask for instead of knowing joint classes: the
// bowl declares it with its paraboloid's graph, a model without such a joint
// does not, and a surface without a graph form declares the body but no graph.

#include <gtest/gtest.h>

#include <string>

#include "hamilton/graph_surface.hpp"
#include "hamilton/particle_on_surface.hpp"
#include "model/load_model.hpp"
#include "model/yaml_loader.hpp"
#include "schemes/cvode_scheme.hpp"
#include "schemes/implicit_scheme.hpp"

namespace hamilton {
namespace {

Model model_file(const char* name) {
  return load_model(std::string(HAMILTON_MODELS_DIR) + "/" + name);
}

TEST(ParticleOnSurface, TheBowlDeclaresItsParticleAndParaboloid) {
  const Model bowl = model_file("bowl.yaml");
  const ParticleOnSurface* c = single_particle_on_surface(bowl.system);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->body, bowl.system.bodies().front().get());
  ASSERT_NE(c->graph, nullptr);
  EXPECT_TRUE(c->graph->is_quadratic());
  // z = a x^2 + b y^2 with a = b = 0.5 1/m (models/bowl.yaml).
  const GraphSurface::Graph g = c->graph->graph(0.3, -0.7);
  EXPECT_DOUBLE_EQ(g.f, 0.5 * 0.09 + 0.5 * 0.49);
  EXPECT_DOUBLE_EQ(g.grad.x(), 0.3);
  EXPECT_DOUBLE_EQ(g.grad.y(), -0.7);
  EXPECT_EQ(g.hess, Eigen::Matrix2d::Identity());
  std::string why;
  EXPECT_TRUE(ImplicitScheme::applies(bowl.system, &why)) << why;
  EXPECT_TRUE(CvodeScheme::minimal_form_applies(bowl.system, &why)) << why;
}

TEST(ParticleOnSurface, AbsentWithoutSuchAJoint) {
  const Model s2 = model_file("S2_double_pendulum.yaml");
  EXPECT_EQ(single_particle_on_surface(s2.system), nullptr);
  for (const auto& c : s2.system.constraints()) EXPECT_EQ(c->particle_on_surface(), nullptr);
  std::string why;
  EXPECT_FALSE(ImplicitScheme::applies(s2.system, &why));
  EXPECT_FALSE(CvodeScheme::minimal_form_applies(s2.system, &why));
}

TEST(ParticleOnSurface, ASphereHasNoGraphForm) {
  const Model m = load_yaml_model_from_string(
      "bodies:\n"
      "  - {name: p, type: particle, mass: 1, position: [0, 0, -1], velocity: [0.1, 0, 0]}\n"
      "joints:\n"
      "  - {name: on, type: point_on_surface, body: p,\n"
      "     surface: {type: sphere, centre: [0, 0, 0], radius: 1}}\n",
      "sphere.yaml");
  const ParticleOnSurface* c = single_particle_on_surface(m.system);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->body, m.system.bodies().front().get());
  EXPECT_EQ(c->graph, nullptr);
  std::string why;
  EXPECT_FALSE(ImplicitScheme::applies(m.system, &why));
  EXPECT_EQ(why, "the implicit scheme needs a quadric surface of the form z = f(x, y)");
}

}  // namespace
}  // namespace hamilton
