#include "spring.hpp"

#include <cmath>

#include "damper.hpp"
#include "effect_yaml.hpp"
#include "hamilton/errors.hpp"
#include "joints/frame_yaml.hpp"
#include "model/field_readers.hpp"

namespace hamilton {

LinearSpring::LinearSpring(std::string name, PointPair ends, double stiffness, double rest_length)
    : Potential(std::move(name), ends.bodies()),
      ends_(std::move(ends)),
      k_(stiffness),
      L0_(rest_length) {
  if (!(std::isfinite(stiffness) && stiffness >= 0.0))
    throw ModelError("effect '" + this->name() + "': stiffness must be >= 0 (N/m)");
  if (!(std::isfinite(rest_length) && rest_length >= 0.0))
    throw ModelError("effect '" + this->name() + "': rest length must be >= 0 (m)");
}

double LinearSpring::energy(const VectorView& q) const {
  const double stretch = length(q) - L0_;
  return 0.5 * k_ * stretch * stretch;
}

void LinearSpring::gradient(const VectorView& q, VectorOut dV) const {
  // dV/dq = k (l - L0)/l C^T d.
  const Vector3 d = ends_.separation(q);
  const double l = d.norm();
  const double a = l > 0.0 ? k_ * (1.0 - L0_ / l) : (L0_ == 0.0 ? k_ : 0.0);
  dV.noalias() = ends_.C().transpose() * (a * d);
}

void LinearSpring::hessian(const VectorView& q, MatrixOut H) const {
  // d2V/dq2 = k (1 - L0/l) C^T C + k L0 / l^3 (C^T d)(C^T d)^T.
  const Vector3 d = ends_.separation(q);
  const double l = d.norm();
  if (!(l > 0.0)) {
    H = (L0_ == 0.0 ? k_ : 0.0) * ends_.CtC();
    return;
  }
  const PointPair::LocalVector Ctd = ends_.transpose_times(d);
  H = k_ * (1.0 - L0_ / l) * ends_.CtC();
  H.noalias() += (k_ * L0_ / (l * l * l)) * Ctd * Ctd.transpose();
}

void LinearSpring::discrete_gradient(const VectorView& q1, const VectorView& q2,
                                     VectorOut dV) const {
  // dV = s C^T (d1 + d2), s = k/2 (1 - 2 L0 / (l1 + l2)).
  const Vector3 d1 = ends_.separation(q1), d2 = ends_.separation(q2);
  const double lsum = d1.norm() + d2.norm();
  const double s = lsum > 0.0 ? 0.5 * k_ * (1.0 - 2.0 * L0_ / lsum) : (L0_ == 0.0 ? 0.5 * k_ : 0.0);
  dV.noalias() = ends_.C().transpose() * (s * (d1 + d2));
}

void LinearSpring::discrete_gradient_derivative(const VectorView& q1, const VectorView& q2,
                                                MatrixOut H) const {
  // d/dq2 [s C^T (d1 + d2)] = s C^T C + C^T (d1 + d2) (ds/dq2)^T,
  // ds/dq2 = k L0 / (l1 + l2)^2 dl2/dq2,  dl2/dq2 = C^T d2 / l2.
  const Vector3 d1 = ends_.separation(q1), d2 = ends_.separation(q2);
  const double l2 = d2.norm();
  const double lsum = d1.norm() + l2;
  if (!(lsum > 0.0)) {
    H = (L0_ == 0.0 ? 0.5 * k_ : 0.0) * ends_.CtC();
    return;
  }
  const double s = 0.5 * k_ * (1.0 - 2.0 * L0_ / lsum);
  H = s * ends_.CtC();
  if (L0_ == 0.0 || !(l2 > 0.0)) return;
  const PointPair::LocalVector Ct_dsum = ends_.transpose_times(d1 + d2);
  const PointPair::LocalVector Ct_d2 = ends_.transpose_times(d2);
  H.noalias() += (k_ * L0_ / (lsum * lsum * l2)) * Ct_dsum * Ct_d2.transpose();
}

}  // namespace hamilton

namespace hamilton {
namespace {

// The spring's rest length: `rest_length`, or the initial distance of its
// ends when the file's poses give it (rigid bodies and the world).
double rest_length(YamlMap& node, const std::array<Attachment, 2>& at, const YamlField& where) {
  if (auto f = node.optional("rest_length")) return non_negative(*f, "m");
  std::optional<Vector3> x[2];
  for (std::size_t i = 0; i < 2; ++i) {
    x[i] = initial_world_point(at[i].body, at[i].point);
    if (!x[i])
      where.fail(
          "give 'rest_length': the initial length is known only for rigid bodies and the "
          "world, and body '" +
          at[i].body->name() + "' is a " + std::string(at[i].body->type()));
  }
  return (*x[0] - *x[1]).norm();
}

std::vector<BuiltEffect> build_spring_group(YamlMap& node, const std::string& name,
                                            const BuildContext& ctx) {
  const Ends e = read_attachments(node, ctx);
  PointPair ends = located(e.where, [&] { return PointPair(name, e.at[0], e.at[1]); });
  const double k = non_negative(node.required("stiffness"), "N/m");
  const double L0 = rest_length(node, e.at, e.where);
  std::vector<BuiltEffect> out;
  auto d = node.optional("damping");
  const double c = d ? non_negative(*d, "N s/m") : 0.0;
  if (c > 0.0) {  // damping: 0 adds no damper
    const std::string damper = name + ".damping";
    out.push_back(std::unique_ptr<Force>(
        std::make_unique<LinearDamper>(damper, PointPair(damper, e.at[0], e.at[1]), c)));
  }
  out.insert(out.begin(), std::unique_ptr<Potential>(
                              std::make_unique<LinearSpring>(name, std::move(ends), k, L0)));
  return out;
}

}  // namespace
}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(effect, spring) {
  using namespace hamilton;
  ComponentType t;
  t.summary =
      "a linear spring between two body points, V = k (|d| - L0)^2 / 2; with damping also a damper";
  t.fields = {
      {"name", "", "", "the effect's name"},
      {"bodies", "", "", "[A, B]: either may be 'world'"},
      {"point_A", "m", "[0, 0, 0]", "on A, in A's frame (world coordinates for 'world')"},
      {"point_B", "m", "[0, 0, 0]", "on B, in B's frame"},
      {"stiffness", "N/m", "", ">= 0"},
      {"rest_length", "m", "the initial length", ">= 0"},
      {"damping", "N s/m", "0", "> 0 adds a damper NAME.damping along the same points"},
  };
  t.build_effect = build_spring_group;
  const std::string effect =
      std::string(kEffectCaseBodies) + "effects:\n  - {name: tested, type: spring, ";
  t.conformance = ConformanceFixture{
      {false, false, 0, false},
      {{"rigid-rigid", effect + "bodies: [A, B], point_A: [0.1, 0, 0.2], point_B: [0, -0.1, 0.1], "
                                "stiffness: 40, rest_length: 0.3}\n"},
       {"world-particle",
        effect + "bodies: [world, P], point_A: [0, 0, 1], stiffness: 12, rest_length: 0.5}\n"},
       {"near-singular: the ends 1e-3 apart",
        effect +
            "bodies: [world, P], point_A: [0.351, 0.05, 0.4], stiffness: 40, rest_length: 0.2}\n",
        1e-4}}};
  return t;
}
