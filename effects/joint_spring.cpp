#include "joint_spring.hpp"

#include <cmath>
#include <numbers>

#include "effect_yaml.hpp"
#include "hamilton/errors.hpp"
#include "model/field_readers.hpp"

namespace hamilton {

namespace {

using Local = ScalarJointCoordinate::LocalVector;

}  // namespace

JointSpring::JointSpring(std::string name, const Constraint& joint, double stiffness,
                         double rest_position, int coordinate)
    : Potential(std::move(name), joint.bodies()),
      theta_(
          ScalarJointCoordinate::for_element("effect '" + this->name() + "'", joint, coordinate)),
      k_(stiffness),
      theta0_(rest_position) {
  if (!(std::isfinite(stiffness) && stiffness >= 0.0))
    throw ModelError("effect '" + this->name() + "': stiffness must be finite and >= 0");
  if (!std::isfinite(rest_position))
    throw ModelError("effect '" + this->name() + "': rest position must be finite");
}

double JointSpring::deflection(const VectorView& q) const {
  const double d = theta_.value(q) - theta0_;
  return theta_.is_angle() ? std::remainder(d, 2.0 * std::numbers::pi) : d;
}

double JointSpring::energy(const VectorView& q) const {
  const double d = deflection(q);
  return 0.5 * k_ * d * d;
}

void JointSpring::gradient(const VectorView& q, VectorOut dV) const {
  theta_.gradient(q, dV);
  dV *= k_ * deflection(q);
}

void JointSpring::hessian(const VectorView& q, MatrixOut H) const {
  // k grad grad^T + k delta d2theta.
  Local g(theta_.local_size());
  theta_.gradient(q, g);
  H.noalias() = k_ * g * g.transpose();
  theta_.add_hessian(q, k_ * deflection(q), H);
}

double JointSpring::secant_slope(const VectorView& q1, const VectorView& q2,
                                 double& slope_derivative) const {
  // s = (V2 - V1) / dtheta = k/2 (delta2^2 - delta1^2) / dtheta. Without a
  // crossing of delta = +-pi, delta2 - delta1 = dtheta and s = k/2 (delta1 +
  // delta2), free of 0/0; ds/dq2 = slope_derivative grad theta(q2).
  const double d1 = deflection(q1), d2 = deflection(q2);
  const double dtheta = theta_.increment(q1, q2);
  if (std::abs(d2 - d1 - dtheta) < std::numbers::pi) {
    slope_derivative = 0.5 * k_;
    return 0.5 * k_ * (d1 + d2);
  }
  const double s = 0.5 * k_ * (d2 - d1) * (d2 + d1) / dtheta;
  slope_derivative = (k_ * d2 - s) / dtheta;  // d/dq2 of k/2 (d2^2 - d1^2) / dtheta
  return s;
}

void JointSpring::discrete_gradient(const VectorView& q1, const VectorView& q2,
                                    VectorOut dV) const {
  double ds = 0.0;
  const double s = secant_slope(q1, q2, ds);
  theta_.discrete_gradient(q1, q2, dV);
  dV *= s;
}

void JointSpring::discrete_gradient_derivative(const VectorView& q1, const VectorView& q2,
                                               MatrixOut H) const {
  // d/dq2 (s Gd) = Gd (ds/dq2)^T + s dGd/dq2.
  double ds = 0.0;
  const double s = secant_slope(q1, q2, ds);
  Local Gd(theta_.local_size()), g2(theta_.local_size());
  theta_.discrete_gradient(q1, q2, Gd);
  theta_.gradient(q2, g2);
  H.noalias() = ds * Gd * g2.transpose();
  theta_.add_discrete_gradient_derivative(q1, q2, s, H);
}

}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(effect, joint_spring) {
  using namespace hamilton;
  ComponentType t;
  t.summary =
      "a spring on a joint coordinate, V = k (theta - theta0)^2 / 2 (an angle: wound through +-pi)";
  t.fields = {
      {"name", "", "", "the effect's name"},
      {"joint", "", "", "a joint with an angle or displacement coordinate"},
      {"coordinate", "", "its only coordinate", "which, when the joint has several"},
      {"stiffness", "N m/rad or N/m", "", ">= 0"},
      {"rest_position", "rad or m", "0", ""},
  };
  t.build_effect = [](YamlMap& node, const std::string& name, const BuildContext& ctx) {
    const JointTarget target = read_joint_target(node, ctx);
    const double k = non_negative(node.required("stiffness"), "N m/rad or N/m");
    auto rest = node.optional("rest_position");
    const double theta0 = rest ? rest->number() : 0.0;  // rad or m
    std::vector<BuiltEffect> out;
    out.push_back(std::unique_ptr<Potential>(located(target.where, [&] {
      return std::make_unique<JointSpring>(name, target.joint, k, theta0, target.coordinate);
    })));
    return out;
  };
  const std::string joints = kJointElementCaseModel;
  t.conformance = ConformanceFixture{
      {false, false, 0, false},
      {{"on a hinge angle", joints + "effects:\n  - {name: tested, type: joint_spring, joint: "
                                     "hinge, stiffness: 5, rest_position: 0.4}\n"},
       {"on a slide displacement",
        joints + "effects:\n  - {name: tested, type: joint_spring, joint: slide, coordinate: "
                 "displacement, stiffness: 20, rest_position: 0.1}\n"},
       {"near-singular: at the cusp opposite the rest angle",
        joints + "effects:\n  - {name: tested, type: joint_spring, joint: hinge, stiffness: 5, "
                 "rest_position: 3.14159}\n",
        1e-4}}};
  return t;
}
