#include "viscous_drag.hpp"

#include <cmath>

#include "effect_yaml.hpp"
#include "hamilton/body.hpp"
#include "hamilton/errors.hpp"
#include "model/field_readers.hpp"

namespace hamilton {

ViscousDrag::ViscousDrag(std::string name, const Body& body, const Vector3& point_B,
                         double coefficient)
    : Force(std::move(name), {&body}), c_(coefficient) {
  if (!(std::isfinite(coefficient) && coefficient >= 0.0))
    throw ModelError("effect '" + this->name() + "': drag coefficient must be >= 0 (N s/m)");
  const Matrix B = body.point_map(point_B);
  BtB_ = B.transpose() * B;
}

void ViscousDrag::evaluate(const VectorView&, const VectorView& v, double, VectorOut Q) const {
  Q.noalias() = -c_ * (BtB_ * v);
}

void ViscousDrag::jacobians(const VectorView&, const VectorView&, double, MatrixOut dQ_dq,
                            MatrixOut dQ_dv) const {
  dQ_dq.setZero();
  dQ_dv = -c_ * BtB_;
}

}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(effect, viscous_drag) {
  using namespace hamilton;
  ComponentType t;
  t.summary = "linear drag -c v at a body point";
  t.fields = {
      {"name", "", "", "the effect's name"},
      {"body", "", "", "the body"},
      {"point", "m", "[0, 0, 0]", "in the body's frame"},
      {"coefficient", "N s/m", "", ">= 0"},
  };
  t.build_effect = [](YamlMap& node, const std::string& name, const BuildContext& ctx) {
    const Body& body = ctx.bodies.get(node.required("body"));
    const Vector3 point = body_point(node, "point", body);  // body frame, m
    const double c = non_negative(node.required("coefficient"), "N s/m");
    std::vector<BuiltEffect> out;
    out.push_back(std::unique_ptr<Force>(std::make_unique<ViscousDrag>(name, body, point, c)));
    return out;
  };
  t.conformance = ConformanceFixture{
      {},
      {{"at a rigid body's point", std::string(kEffectCaseBodies) +
                                       "effects:\n  - {name: tested, type: viscous_drag, body: "
                                       "A, point: [0.2, 0, -0.1], coefficient: 0.4}\n"},
       {"on a particle",
        std::string(kEffectCaseBodies) +
            "effects:\n  - {name: tested, type: viscous_drag, body: P, coefficient: 1.5}\n"}}};
  return t;
}
