#include "joint_damper.hpp"

#include <cmath>

#include "effect_yaml.hpp"
#include "hamilton/errors.hpp"
#include "model/field_readers.hpp"

namespace hamilton {

namespace {

using Local = ScalarJointCoordinate::LocalVector;

}  // namespace

JointDamper::JointDamper(std::string name, const Constraint& joint, double damping, int coordinate)
    : Force(std::move(name), joint.bodies()),
      joint_(&joint),
      coordinate_(coordinate),
      theta_(
          ScalarJointCoordinate::for_element("effect '" + this->name() + "'", joint, coordinate)),
      c_(damping) {
  if (!(std::isfinite(damping) && damping >= 0.0))
    throw ModelError("effect '" + this->name() + "': damping must be finite and >= 0");
}

void JointDamper::evaluate(const VectorView& q, const VectorView& v, double, VectorOut Q) const {
  set_force(theta_.expand(q), v, Q);
}

void JointDamper::set_force(const ScalarJointCoordinate::Expansion& x, const VectorView& v,
                            VectorOut Q) const {
  const Local& g = x.gradient();
  Q = (-c_ * g.dot(v)) * g;
}

void JointDamper::jacobians(const VectorView& q, const VectorView& v, double, MatrixOut dQ_dq,
                            MatrixOut dQ_dv) const {
  // Q = -c (g . v) g:  dQ/dv = -c g g^T,  dQ/dq = -c [g (H v)^T + (g . v) H], H = d2theta/dq2.
  // One expansion of theta gives g, H v (without H) and H added in place.
  const ScalarJointCoordinate::Expansion x = theta_.expand(q);
  const Local& g = x.gradient();
  dQ_dv.noalias() = (-c_ * g) * g.transpose();
  dQ_dq.noalias() = (-c_ * g) * x.hessian_times(v).transpose();
  x.add_hessian(-c_ * g.dot(v), dQ_dq);
}

void JointDamper::add_jacobians_times(const VectorView& q, const VectorView& v, double, double a,
                                      double b, const MatrixView& X, MatrixOut Y) const {
  add_product(theta_.expand(q), v, a, b, X, Y);
}

void JointDamper::evaluate_with_jacobians_times(const VectorView& q, const VectorView& v, double,
                                                VectorOut Q, double a, double b,
                                                const MatrixView& X, MatrixOut Y) const {
  // One expansion of theta for both (evaluate() and the product each expand it).
  const ScalarJointCoordinate::Expansion x = theta_.expand(q);
  set_force(x, v, Q);
  add_product(x, v, a, b, X, Y);
}

void JointDamper::add_product(const ScalarJointCoordinate::Expansion& x, const VectorView& v,
                              double a, double b, const MatrixView& X, MatrixOut Y) const {
  // With jacobians()'s terms: (a dQ/dq + b dQ/dv) X
  //   = g (-c (a H v + b g))^T X + (-c a (g . v)) H X,
  // g = f_c g_c + f_s g_s putting the first term on the invariants' gradients.
  const Local& g = x.gradient();
  const Local w = (-c_ * a) * x.hessian_times(v) + (-c_ * b) * g;
  x.add_outer_and_hessian_times(x.cos_weight() * w, x.sin_weight() * w, -c_ * a * g.dot(v), X, Y);
}

}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(effect, joint_damper) {
  using namespace hamilton;
  ComponentType t;
  t.summary = "a damper on a joint coordinate's rate: generalized force -c theta_dot";
  t.fields = {
      {"name", "", "", "the effect's name"},
      {"joint", "", "", "a joint with an angle or displacement coordinate"},
      {"coordinate", "", "its only coordinate", "which, when the joint has several"},
      {"damping", "N m s/rad or N s/m", "", ">= 0"},
  };
  t.build_effect = [](YamlMap& node, const std::string& name, const BuildContext& ctx) {
    const JointTarget target = read_joint_target(node, ctx);
    const double c = non_negative(node.required("damping"), "N m s/rad or N s/m");
    std::vector<BuiltEffect> out;
    out.push_back(std::unique_ptr<Force>(located(target.where, [&] {
      return std::make_unique<JointDamper>(name, target.joint, c, target.coordinate);
    })));
    return out;
  };
  t.urdf_damping = UrdfDamping{[](const std::string& name, const Constraint& joint, double c) {
    return std::make_unique<JointDamper>(name, joint, c);
  }};
  const std::string joints = kJointElementCaseModel;
  t.conformance = ConformanceFixture{
      {},
      {{"on a hinge angle",
        joints + "effects:\n  - {name: tested, type: joint_damper, joint: hinge, damping: 0.7}\n"},
       {"on a cylindrical's angle", joints + "effects:\n  - {name: tested, type: joint_damper, "
                                             "joint: slide, coordinate: angle, damping: 1.3}\n"}}};
  return t;
}
