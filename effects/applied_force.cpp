#include "applied_force.hpp"

#include "effect_yaml.hpp"
#include "hamilton/body.hpp"
#include "hamilton/errors.hpp"
#include "model/field_readers.hpp"

namespace hamilton {

AppliedForce::AppliedForce(std::string name, const Body& body, const Vector3& point_B,
                           TimeFunction3 force)
    : Force(std::move(name), {&body}), f_(std::move(force)) {
  if (body.coordinate_count() > 12)
    throw ModelError("effect '" + this->name() + "': body '" + body.name() +
                     "' has too many coordinates (at most 12)");
  B_ = body.point_map(point_B);
}

void AppliedForce::evaluate(const VectorView&, const VectorView&, double t, VectorOut Q) const {
  Q.noalias() = B_.transpose() * force(t);
}

void AppliedForce::jacobians(const VectorView&, const VectorView&, double, MatrixOut dQ_dq,
                             MatrixOut dQ_dv) const {
  dQ_dq.setZero();
  dQ_dv.setZero();
}

}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(effect, force) {
  using namespace hamilton;
  ComponentType t;
  t.summary = "a force of given time history at a body point, in world axes";
  t.fields = {
      {"name", "", "", "the effect's name"},
      {"body", "", "", "the body"},
      {"point", "m", "[0, 0, 0]", "in the body's frame"},
      {"value", "N", "",
       "[x, y, z] of numbers or function maps, or one function map (docs/effects.md)"},
  };
  t.build_effect = [](YamlMap& node, const std::string& name, const BuildContext& ctx) {
    const Body& body = ctx.bodies.get(node.required("body"));
    const Vector3 point = body_point(node, "point", body);  // body frame, m
    TimeFunction3 f = read_load(node.required("value"));    // N
    std::vector<BuiltEffect> out;
    out.push_back(
        std::unique_ptr<Force>(std::make_unique<AppliedForce>(name, body, point, std::move(f))));
    return out;
  };
  t.conformance = ConformanceFixture{
      {},
      {{"a sine load on a rigid body's point",
        std::string(kEffectCaseBodies) +
            "effects:\n  - {name: tested, type: force, body: A, point: [0.1, -0.2, 0.3],\n"
            "     value: [1, {function: sine, amplitude: 2, frequency: 1.5}, -3]}\n"}}};
  return t;
}
