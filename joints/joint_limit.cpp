#include "joint_limit.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "hamilton/errors.hpp"
#include "joints/joint_coordinates.hpp"
#include "model/component_registry.hpp"

namespace hamilton {

namespace {
double checked(const std::string& name, double lower, double upper, double e, bool angle) {
  std::ostringstream why;
  if (!(std::isfinite(lower) && std::isfinite(upper) && lower < upper))
    why << "the limits must be finite with lower < upper (got [" << lower << ", " << upper << "])";
  else if (angle && !(upper - lower < 2.0 * std::numbers::pi))
    why << "an angle's range must be shorter than 2 pi rad (got " << upper - lower << " rad)";
  else if (!(e >= 0.0 && e <= 1.0))
    why << "the restitution must be in [0, 1] (got " << e << ")";
  if (!why.str().empty()) throw ModelError("joint limit '" + name + "': " + why.str());
  return e;
}
}  // namespace

int limited_coordinate(YamlMap& node, const Constraint& joint, const YamlField& joint_field) {
  const JointCoordinates* jc = joint_coordinates_of(joint);
  const int count = jc ? jc->joint_coordinate_count() : 0;
  if (count == 0)
    joint_field.fail("joint '" + joint.name() + "' (" + std::string(joint.type()) +
                     ") has no joint coordinate to limit");
  auto f = node.optional("coordinate");
  if (!f) {
    if (count > 1)
      joint_field.fail("joint '" + joint.name() + "' has " + std::to_string(count) +
                       " coordinates: name one with 'coordinate'");
    return 0;
  }
  const std::string wanted = f->string();
  std::string known;
  for (int i = 0; i < count; ++i) {
    if (jc->joint_coordinate_name(i) == wanted) return i;
    known += (i ? ", " : "") + jc->joint_coordinate_name(i);
  }
  f->fail("joint '" + joint.name() + "' has no coordinate '" + wanted + "' (it has " + known + ")");
}

JointLimit::JointLimit(std::string name, const Constraint& joint, int coordinate, double lower,
                       double upper, double restitution)
    : Constraint(std::move(name), joint.bodies()),
      theta_(ScalarJointCoordinate::for_element("joint limit '" + this->name() + "'", joint,
                                                coordinate)),
      joint_(joint.name()),
      lower_(lower),
      upper_(upper),
      restitution_(checked(this->name(), lower, upper, restitution, theta_.is_angle())) {}

std::string JointLimit::row_label(int r) const {
  std::ostringstream s;
  s << (r == 0 ? "lower limit " : "upper limit ") << (r == 0 ? lower_ : upper_)
    << (theta_.is_angle() ? " rad" : " m") << " of '" << joint_ << "'";
  return s.str();
}

double JointLimit::coordinate(const VectorView& q) const {
  const double x = theta_.value(q);
  if (!theta_.is_angle()) return x;
  const double mid = 0.5 * (lower_ + upper_);
  return mid + std::remainder(x - mid, 2.0 * std::numbers::pi);
}

void JointLimit::evaluate(const VectorView& q, double, VectorOut g) const {
  const double x = coordinate(q);
  g[0] = x - lower_;
  g[1] = upper_ - x;
}

void JointLimit::jacobian(const VectorView& q, double, MatrixOut G) const {
  ScalarJointCoordinate::LocalVector grad(theta_.local_size());
  theta_.gradient(q, grad);
  G.row(0) = grad.transpose();
  G.row(1) = -grad.transpose();
}

void JointLimit::hessian_contract(const VectorView& q, double, const VectorView& mu,
                                  MatrixOut H) const {
  H.setZero();
  theta_.add_hessian(q, mu[0] - mu[1], H);
}

void JointLimit::discrete_gradient(const VectorView& q1, const VectorView& q2, double,
                                   MatrixOut Gd) const {
  ScalarJointCoordinate::LocalVector grad(theta_.local_size());
  theta_.discrete_gradient(q1, q2, grad);
  Gd.row(0) = grad.transpose();
  Gd.row(1) = -grad.transpose();
}

void JointLimit::discrete_gradient_derivative(const VectorView& q1, const VectorView& q2, double,
                                              const VectorView& mu, MatrixOut H) const {
  H.setZero();
  theta_.add_discrete_gradient_derivative(q1, q2, mu[0] - mu[1], H);
}

void JointLimit::acceleration_bias(const VectorView& q, const VectorView& v, double,
                                   VectorOut bias) const {
  ScalarJointCoordinate::LocalMatrix H =
      ScalarJointCoordinate::LocalMatrix::Zero(theta_.local_size(), theta_.local_size());
  theta_.add_hessian(q, 1.0, H);
  bias[0] = v.dot(H * v);
  bias[1] = -bias[0];
}

}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(joint, joint_limit) {
  using namespace hamilton;
  ComponentType t;
  t.summary =
      "stops on a joint coordinate: lower <= angle (rad) or displacement (m) <= upper, "
      "unilateral, with Newton restitution at the stop (2 rows); `limits: [lower, upper]` on a "
      "one-coordinate joint is the short form";
  t.fields = {
      {"name", "", "", "the limit's name"},
      {"joint", "", "",
       "a joint listed before (revolute, prismatic, screw, cylindrical, universal, planar)"},
      {"coordinate", "", "its only one", "which of the joint's coordinates, by name"},
      {"lower", "rad or m", "", "the lower stop"},
      {"upper", "rad or m", "", "the upper stop (an angle's range under 2 pi)"},
      {"restitution", "", "0", "Newton's coefficient e in [0, 1] at the stops (0: a dead stop)"},
  };
  t.build_joint = [](YamlMap& node, const std::string& name,
                     const BuildContext& ctx) -> std::unique_ptr<Constraint> {
    const YamlField joint_field = node.required("joint");
    const Constraint& joint = ctx.bodies.joint(joint_field);
    const int coordinate = limited_coordinate(node, joint, joint_field);
    const double lower = node.required("lower").number();
    const double upper = node.required("upper").number();
    double e = 0.0;
    if (auto f = node.optional("restitution")) e = f->number();
    return std::make_unique<JointLimit>(name, joint, coordinate, lower, upper, e);
  };
  t.coordinate_limits = CoordinateLimits{
      [](const std::string& name, const Constraint& joint, double lower, double upper, double e) {
        return std::make_unique<JointLimit>(name, joint, 0, lower, upper, e);
      }};
  const std::string cases =
      "bodies:\n"
      "  - {name: A, type: rigid_body, mass: 1.1, inertia: {ixx: 0.3, iyy: 0.25, izz: 0.2},\n"
      "     position: [0.1, 0.2, 0.3], orientation: {rpy: [0.4, -0.3, 0.9]},\n"
      "     angular_velocity: [0.3, -0.5, 0.8]}\n"
      "  - {name: B, type: rigid_body, mass: 0.8, inertia: {ixx: 0.2, iyy: 0.3, izz: 0.15},\n"
      "     position: [0.6, -0.1, 0.5], orientation: {rpy: [-1.0, 0.5, 0.2]},\n"
      "     velocity: [0.2, 0.1, -0.3], angular_velocity: [-0.7, 0.2, 1.1]}\n"
      "joints:\n"
      "  - {name: hinge, type: revolute, bodies: [world, A], anchor: [0, 0, 0.5], axis: [0.2, "
      "0.1, 1]}\n"
      "  - {name: slide, type: cylindrical, bodies: [A, B], anchor: [0.4, 0, 0.4], axis: [1, 0.3, "
      "-0.2]}\n";
  // A screw and a universal joint, turned away from their zero angles.
  const std::string turning =
      "bodies:\n"
      "  - {name: C, type: rigid_body, mass: 0.9, inertia: {ixx: 0.2, iyy: 0.3, izz: 0.25},\n"
      "     position: [-0.4, 0.3, 0.2], orientation: {rpy: [0.3, 0.2, -0.5]},\n"
      "     angular_velocity: [0.6, -0.4, 0.3]}\n"
      "  - {name: D, type: rigid_body, mass: 1.2, inertia: {ixx: 0.1, iyy: 0.1, izz: 0.15},\n"
      "     position: [0.2, -0.5, 0.1], orientation: {rpy: [0, 0, 1.1]},\n"
      "     angular_velocity: [0, 0, 1.5]}\n"
      "joints:\n"
      "  - {name: cross, type: universal, bodies: [world, C],\n"
      "     frame_A: {position: [-0.4, 0.3, 0.2], orientation: {rpy: [0.5, -0.2, 0.1]}}}\n"
      "  - {name: nut, type: screw, bodies: [world, D], frame_A: {position: [0.2, -0.5, 0.045]}, "
      "pitch: 0.05}\n";
  // A prismatic and a planar joint, moved away from their zero coordinates.
  const std::string sliding =
      "bodies:\n"
      "  - {name: E, type: rigid_body, mass: 0.7, inertia: {ixx: 0.1, iyy: 0.15, izz: 0.2},\n"
      "     position: [0.3, 0.1, -0.2], orientation: {rpy: [0.2, -0.1, 0.3]},\n"
      "     velocity: [0.4, 0.2, -0.1]}\n"
      "  - {name: P, type: rigid_body, mass: 1.0, inertia: {ixx: 0.2, iyy: 0.15, izz: 0.25},\n"
      "     position: [0.5, -0.4, 0.0], orientation: {rpy: [0, 0, 0.7]},\n"
      "     velocity: [0.1, -0.3, 0], angular_velocity: [0, 0, 0.9]}\n"
      "joints:\n"
      "  - {name: rail, type: prismatic, bodies: [world, E], anchor: [0.1, 0.0, -0.1], axis: [1, "
      "0.5, -0.5]}\n"
      "  - {name: table, type: planar, bodies: [world, P]}\n";
  t.conformance = ConformanceFixture{
      {false, false, 0},
      {{"a hinge's angle",
        cases + "  - {name: tested, type: joint_limit, joint: hinge, lower: -1.0, upper: 2.5}\n"},
       {"a hinge's angle, range past pi",
        cases + "  - {name: tested, type: joint_limit, joint: hinge, lower: 0.5, upper: 4.0}\n"},
       {"a cylindrical joint's displacement",
        cases + "  - {name: tested, type: joint_limit, joint: slide, coordinate: displacement, "
                "lower: -0.3, upper: 0.4}\n"},
       {"a cylindrical joint's angle",
        cases + "  - {name: tested, type: joint_limit, joint: slide, coordinate: angle, lower: "
                "-2.0, upper: 1.5}\n"},
       {"a screw joint's angle",
        turning + "  - {name: tested, type: joint_limit, joint: nut, lower: -0.5, upper: 3.5}\n"},
       {"a universal joint's first angle",
        turning + "  - {name: tested, type: joint_limit, joint: cross, coordinate: angle_x, lower: "
                  "-1.0, upper: 0.8}\n"},
       {"a universal joint's second angle",
        turning + "  - {name: tested, type: joint_limit, joint: cross, coordinate: angle_y, lower: "
                  "-0.3, upper: 1.2}\n"},
       {"a prismatic joint's displacement",
        sliding + "  - {name: tested, type: joint_limit, joint: rail, lower: -0.2, upper: 0.9}\n"},
       {"a planar joint's angle",
        sliding + "  - {name: tested, type: joint_limit, joint: table, coordinate: angle, lower: "
                  "-1.0, upper: 2.0}\n"},
       {"a planar joint's y",
        sliding + "  - {name: tested, type: joint_limit, joint: table, coordinate: y, lower: -1.0, "
                  "upper: 0.5}\n"}}};
  return t;
}
