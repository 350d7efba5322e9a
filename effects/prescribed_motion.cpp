#include "prescribed_motion.hpp"

#include <cmath>
#include <numbers>

#include "effect_yaml.hpp"
#include "hamilton/errors.hpp"
#include "joints/joint_coordinates.hpp"

namespace hamilton {

namespace {

using Local = ScalarJointCoordinate::LocalVector;
using LocalMatrix = ScalarJointCoordinate::LocalMatrix;

}  // namespace

PrescribedMotion::PrescribedMotion(std::string name, const Constraint& joint, TimeFunction position,
                                   int coordinate)
    : Constraint(std::move(name), joint.bodies()),
      theta_(ScalarJointCoordinate::for_element("joint '" + this->name() + "' (prescribed_motion)",
                                                joint, coordinate)),
      f_(std::move(position)) {
  const JointCoordinates* jc = joint_coordinates_of(joint);
  label_ = joint.name() + "." + jc->joint_coordinate_name(coordinate) + " - f(t)";
}

void PrescribedMotion::evaluate(const VectorView& q, double t, VectorOut g) const {
  const double r = theta_.value(q) - f_(t);
  g[0] = theta_.is_angle() ? std::remainder(r, 2.0 * std::numbers::pi) : r;
}

void PrescribedMotion::jacobian(const VectorView& q, double, MatrixOut G) const {
  Local grad(theta_.local_size());
  theta_.gradient(q, grad);
  G.row(0) = grad.transpose();
}

void PrescribedMotion::hessian_contract(const VectorView& q, double, const VectorView& mu,
                                        MatrixOut H) const {
  H.setZero();
  theta_.add_hessian(q, mu[0], H);
}

void PrescribedMotion::discrete_gradient(const VectorView& q1, const VectorView& q2, double,
                                         MatrixOut Gd) const {
  Local grad(theta_.local_size());
  theta_.discrete_gradient(q1, q2, grad);
  Gd.row(0) = grad.transpose();
}

void PrescribedMotion::discrete_gradient_derivative(const VectorView& q1, const VectorView& q2,
                                                    double, const VectorView& mu,
                                                    MatrixOut H) const {
  H.setZero();
  theta_.add_discrete_gradient_derivative(q1, q2, mu[0], H);
}

void PrescribedMotion::time_derivative(const VectorView&, double t, VectorOut g_t) const {
  g_t[0] = -f_.derivative(t);
}

void PrescribedMotion::acceleration_bias(const VectorView& q, const VectorView& v, double t,
                                         VectorOut bias) const {
  // v^T H v + 2 (dG/dt) v + d2g/dt2, with dG/dt = 0 and d2g/dt2 = -f''(t).
  const Index n = theta_.local_size();
  LocalMatrix H = LocalMatrix::Zero(n, n);
  theta_.add_hessian(q, 1.0, H);
  bias[0] = v.dot(H * v) - f_.second_derivative(t);
}

}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(joint, prescribed_motion) {
  using namespace hamilton;
  ComponentType t;
  t.summary = "drives a joint coordinate along a time function (1 row, rheonomic)";
  t.fields = {
      {"name", "", "", "the joint's name"},
      {"joint", "", "", "a joint listed before it, with an angle or displacement coordinate"},
      {"coordinate", "", "its only coordinate", "which, when the joint has several"},
      {"position", "rad or m", "", "a number or a scalar function map"},
  };
  t.build_joint = [](YamlMap& node, const std::string& name,
                     const BuildContext& ctx) -> std::unique_ptr<Constraint> {
    const JointTarget target = read_joint_target(node, ctx);
    const YamlField position = node.required("position");  // rad or m
    TimeFunction f = located(position, [&]() -> TimeFunction {
      return position.is_map() ? read_function_map(position, false)[0]
                               : TimeFunction(TimeFunction::Constant{position.number()});
    });
    return located(target.where, [&] {
      return std::make_unique<PrescribedMotion>(name, target.joint, std::move(f),
                                                target.coordinate);
    });
  };
  const std::string joints = kJointElementCaseModel;
  t.conformance = ConformanceFixture{
      {false, false, 0},
      {{"a hinge angle on a sine",
        joints + "  - {name: tested, type: prescribed_motion, joint: hinge,\n"
                 "     position: {function: sine, amplitude: 0.5, frequency: 0.5}}\n"},
       {"a cylindrical's angle held", joints + "  - {name: tested, type: prescribed_motion, "
                                               "joint: slide, coordinate: angle, position: 0}\n"}}};
  return t;
}
