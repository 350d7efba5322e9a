#include "applied_torque.hpp"

#include <Eigen/Geometry>

#include "effect_yaml.hpp"
#include "hamilton/body.hpp"
#include "hamilton/errors.hpp"

namespace hamilton {

namespace {
// [a]x, so that [a]x y = a x y.
Matrix3 cross_matrix(const Vector3& a) {
  Matrix3 m;
  m << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return m;
}
}  // namespace

AppliedTorque::AppliedTorque(std::string name, const Body& body, TimeFunction3 torque)
    : Force(std::move(name), {&body}), tau_(std::move(torque)) {
  if (!body.has_extent())
    throw ModelError("effect '" + this->name() + "': body '" + body.name() + "' is a " +
                     std::string(body.type()) +
                     ", which has no orientation; a torque needs a rigid body");
  if (body.coordinate_count() > 12)
    throw ModelError("effect '" + this->name() + "': body '" + body.name() +
                     "' has too many coordinates (at most 12)");
  const Vector3 c = body.centre_of_mass();
  const Matrix Bc = body.point_map(c);
  for (int k = 0; k < 3; ++k) D_[k] = body.point_map(c + Vector3::Unit(k)) - Bc;
}

void AppliedTorque::evaluate(const VectorView& q, const VectorView&, double t, VectorOut Q) const {
  const Vector3 tau = torque(t);
  Q.setZero();
  for (const DirectionMap& D : D_) {
    const Vector3 d = D * q;
    Q.noalias() += D.transpose() * (0.5 * tau.cross(d));
  }
}

void AppliedTorque::jacobians(const VectorView&, const VectorView&, double t, MatrixOut dQ_dq,
                              MatrixOut dQ_dv) const {
  const Matrix3 T = 0.5 * cross_matrix(torque(t));
  dQ_dq.setZero();
  for (const DirectionMap& D : D_) {
    const DirectionMap TD = T * D;
    dQ_dq.noalias() += D.transpose() * TD;
  }
  dQ_dv.setZero();
}

}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(effect, torque) {
  using namespace hamilton;
  ComponentType t;
  t.summary = "a torque of given time history on a rigid body, in world axes";
  t.fields = {
      {"name", "", "", "the effect's name"},
      {"body", "", "", "a body with orientation"},
      {"value", "N m", "", "[x, y, z] of numbers or function maps, or one function map"},
  };
  t.build_effect = [](YamlMap& node, const std::string& name, const BuildContext& ctx) {
    const YamlField body_field = node.required("body");
    const Body& body = ctx.bodies.get(body_field);
    if (!body.has_extent())
      body_field.fail("body '" + body.name() + "' is a " + std::string(body.type()) +
                      ", which has no orientation; a torque needs a rigid body");
    TimeFunction3 tau = read_load(node.required("value"));  // N m
    std::vector<BuiltEffect> out;
    out.push_back(
        std::unique_ptr<Force>(std::make_unique<AppliedTorque>(name, body, std::move(tau))));
    return out;
  };
  t.conformance = ConformanceFixture{
      {},
      {{"a ramp torque on a rigid body", std::string(kEffectCaseBodies) +
                                             "effects:\n  - {name: tested, type: torque, body: B, "
                                             "value: {function: ramp, slope: [1, -2, 0.5]}}\n"}}};
  return t;
}
