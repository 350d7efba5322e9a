#include "damper.hpp"

#include <cmath>

#include "effect_yaml.hpp"
#include "hamilton/errors.hpp"
#include "model/field_readers.hpp"

namespace hamilton {

LinearDamper::LinearDamper(std::string name, PointPair ends, double damping)
    : Force(std::move(name), ends.bodies()), ends_(std::move(ends)), c_(damping) {
  if (!(std::isfinite(damping) && damping >= 0.0))
    throw ModelError("effect '" + this->name() + "': damping must be >= 0 (N s/m)");
}

void LinearDamper::evaluate(const VectorView& q, const VectorView& v, double, VectorOut Q) const {
  const Vector3 d = ends_.separation(q);
  const double dd = d.squaredNorm();
  if (!(dd > 0.0)) {
    Q.setZero();
    return;
  }
  const Vector3 u = ends_.C() * v;
  Q.noalias() = ends_.C().transpose() * ((-c_ * d.dot(u) / dd) * d);
}

void LinearDamper::jacobians(const VectorView& q, const VectorView& v, double, MatrixOut dQ_dq,
                             MatrixOut dQ_dv) const {
  // Q = -c (a / e) C^T d with a = d . u, e = d . d:
  //   dQ/dv = -c/e (C^T d)(C^T d)^T,
  //   dQ/dq = -c/e [ (C^T d)(C^T (u - 2 a d / e))^T + a C^T C ].
  const Vector3 d = ends_.separation(q);
  const double e = d.squaredNorm();
  if (!(e > 0.0)) {
    dQ_dq.setZero();
    dQ_dv.setZero();
    return;
  }
  const Vector3 u = ends_.C() * v;
  const double a = d.dot(u);
  const PointPair::LocalVector Ctd = ends_.transpose_times(d);
  const PointPair::LocalVector Ctw = ends_.transpose_times(u - (2.0 * a / e) * d);
  dQ_dv.noalias() = (-c_ / e) * Ctd * Ctd.transpose();
  dQ_dq = (-c_ * a / e) * ends_.CtC();
  dQ_dq.noalias() += (-c_ / e) * Ctd * Ctw.transpose();
}

}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(effect, damper) {
  using namespace hamilton;
  ComponentType t;
  t.summary =
      "a linear damper between two body points: force -c (d . v_rel) d / |d|^2 along the line";
  t.fields = {
      {"name", "", "", "the effect's name"},
      {"bodies", "", "", "[A, B]: either may be 'world'"},
      {"point_A", "m", "[0, 0, 0]", "on A, in A's frame (world coordinates for 'world')"},
      {"point_B", "m", "[0, 0, 0]", "on B, in B's frame"},
      {"damping", "N s/m", "", ">= 0"},
  };
  t.build_effect = [](YamlMap& node, const std::string& name, const BuildContext& ctx) {
    const Ends e = read_attachments(node, ctx);
    PointPair ends = located(e.where, [&] { return PointPair(name, e.at[0], e.at[1]); });
    const double c = non_negative(node.required("damping"), "N s/m");
    std::vector<BuiltEffect> out;
    out.push_back(std::unique_ptr<Force>(std::make_unique<LinearDamper>(name, std::move(ends), c)));
    return out;
  };
  t.conformance = ConformanceFixture{
      {},
      {{"rigid-rigid", std::string(kEffectCaseBodies) +
                           "effects:\n  - {name: tested, type: damper, bodies: [A, "
                           "B], point_A: [0.1, 0, 0.2], damping: 3}\n"},
       {"world-particle", std::string(kEffectCaseBodies) +
                              "effects:\n  - {name: tested, type: damper, bodies: "
                              "[world, P], point_A: [0, 0, 1], damping: 2}\n"}}};
  return t;
}
