#include "gravity.hpp"

#include "effect_yaml.hpp"
#include "hamilton/body.hpp"
#include "hamilton/errors.hpp"

namespace hamilton {

Gravity::Gravity(std::string name, std::vector<const Body*> bodies, const Vector3& g)
    : Potential(std::move(name), std::move(bodies)), g_(g) {
  int n = 0;
  for (const Body* b : this->bodies()) n += b->coordinate_count();
  force_ = Vector::Zero(n);
  int o = 0;
  for (const Body* b : this->bodies()) {
    // Generalized force of m g applied at the centre of mass: C^T (m g).
    force_.segment(o, b->coordinate_count()) =
        b->point_map(b->centre_of_mass()).transpose() * (b->mass() * g_);
    o += b->coordinate_count();
  }
}

}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(effect, gravity) {
  using namespace hamilton;
  ComponentType t;
  t.summary = "a uniform gravity field on all (or the listed) bodies: V = -m g . x_c";
  t.fields = {
      {"name", "", "gravity", "the effect's name"},
      {"acceleration", "m/s^2", "", "g, e.g. [0, 0, -9.81]"},
      {"bodies", "", "every body", "the bodies it acts on"},
  };
  t.build_effect = [](YamlMap& node, const std::string& name, const BuildContext& ctx) {
    const Vector3 g = node.required("acceleration").vector3();  // m/s^2
    std::vector<const Body*> bodies;
    if (auto listed = node.optional("bodies")) {
      for (const YamlField& entry : listed->list(1)) {
        const Body* b = &ctx.bodies.get(entry);
        if (std::find(bodies.begin(), bodies.end(), b) != bodies.end())
          entry.fail("body '" + b->name() + "' is listed twice");
        bodies.push_back(b);
      }
    } else {
      bodies = ctx.bodies.all();
    }
    std::vector<BuiltEffect> out;
    out.push_back(
        std::unique_ptr<Potential>(std::make_unique<Gravity>(name, std::move(bodies), g)));
    return out;
  };
  t.conformance = ConformanceFixture{
      {true, false, 0, true},
      {{"on two rigid bodies and a particle",
        std::string(kEffectCaseBodies) +
            "effects:\n  - {name: tested, type: gravity, acceleration: [0.5, -1, -9.81]}\n"}}};
  return t;
}
