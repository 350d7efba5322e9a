#include "joint_coupler.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "frame_yaml.hpp"
#include "hamilton/body.hpp"
#include "hamilton/errors.hpp"
#include "hamilton/logging.hpp"
#include "joint_coordinates.hpp"

namespace hamilton {

namespace {

std::vector<const Body*> distinct_bodies(const Constraint& a, const Constraint& b) {
  std::vector<const Body*> out = a.bodies();
  for (const Body* body : b.bodies())
    if (std::find(out.begin(), out.end(), body) == out.end()) out.push_back(body);
  return out;
}

std::string coordinate_label(const Constraint& joint, int index) {
  const JointCoordinates* jc = joint_coordinates_of(joint);
  return joint.name() + "." + (jc ? jc->joint_coordinate_name(index) : std::to_string(index));
}

// Where the local coordinates of `joint` sit among those of `all` bodies.
std::vector<Index> local_index(const Constraint& joint, const std::vector<const Body*>& all) {
  std::vector<Index> out;
  for (const Body* body : joint.bodies()) {
    Index start = 0;
    for (const Body* b : all) {
      if (b == body) break;
      start += b->coordinate_count();
    }
    for (int k = 0; k < body->coordinate_count(); ++k) out.push_back(start + k);
  }
  return out;
}

// How a coupler names itself in an error about one of its joints.
std::string owner(const std::string& coupler) { return "joint '" + coupler + "' (coupler)"; }

// The largest denominator looked for in a ratio p/k: gear ratios are small
// fractions, and a larger k would put the spurious branches (2 pi / k apart)
// within reach of a rough initial guess.
constexpr int kMaxRatioDenominator = 4;

// The smallest k <= kMaxRatioDenominator with ratio k an integer, or 0.
int ratio_denominator(double ratio) {
  for (int k = 1; k <= kMaxRatioDenominator; ++k) {
    const double rk = ratio * k;
    if (std::abs(rk - std::round(rk)) <= 1e-12 * std::max(1.0, std::abs(rk))) return k;
  }
  return 0;
}

}  // namespace

JointCoupler::JointCoupler(std::string name, const Constraint& follower, const Constraint& leader,
                           double ratio, double offset, int follower_coordinate,
                           int leader_coordinate)
    : Constraint(std::move(name), distinct_bodies(follower, leader)),
      follower_joint_(&follower),
      leader_joint_(&leader),
      follower_coordinate_(follower_coordinate),
      leader_coordinate_(leader_coordinate),
      follower_{
          ScalarJointCoordinate::for_element(owner(this->name()), follower, follower_coordinate),
          local_index(follower, bodies()), coordinate_label(follower, follower_coordinate)},
      leader_{ScalarJointCoordinate::for_element(owner(this->name()), leader, leader_coordinate),
              local_index(leader, bodies()), coordinate_label(leader, leader_coordinate)},
      ratio_(ratio),
      offset_(offset) {
  const std::string prefix = "joint '" + this->name() + "' (coupler): ";
  if (&follower == &leader && follower_coordinate == leader_coordinate)
    throw ModelError(prefix + "the follower and the leader are the same coordinate '" +
                     follower_.label + "'");
  if (!std::isfinite(ratio)) throw ModelError(prefix + "the ratio must be finite");
  if (!std::isfinite(offset)) throw ModelError(prefix + "the offset must be finite");
  // g's period: 2 pi / k for an angle follower (see the header), none for a
  // displacement follower.
  const bool angle_leader = leader_.coordinate.is_angle();
  const int k = angle_leader ? ratio_denominator(ratio) : 1;
  if (follower_.coordinate.is_angle()) period_ = 2.0 * std::numbers::pi / std::max(k, 1);
  if (angle_leader && (k == 0 || !follower_.coordinate.is_angle()) && ratio != 0.0) {
    std::ostringstream why;
    if (follower_.coordinate.is_angle())
      why << "the ratio " << ratio << " is not a fraction p/k with k <= " << kMaxRatioDenominator;
    else
      why << "a displacement follower does not wrap with it";
    logger()->warn(
        "{}the relation holds only while the leader angle '{}' stays inside (-pi, pi): {}; a "
        "step that takes it through pi fails",
        prefix, leader_.label, why.str());
  }
}

std::string JointCoupler::row_label(int) const {
  std::ostringstream s;
  s << follower_.label << " - " << ratio_ << " " << leader_.label << " - " << offset_;
  return s.str();
}

JointCoupler::Local JointCoupler::gather(const Side& s, const VectorView& q) const {
  Local out(static_cast<Index>(s.index.size()));
  for (std::size_t k = 0; k < s.index.size(); ++k) out[static_cast<Index>(k)] = q[s.index[k]];
  return out;
}

void JointCoupler::scatter_add(const Side& s, const Local& part, double scale, VectorOut out) {
  for (std::size_t k = 0; k < s.index.size(); ++k)
    out[s.index[k]] += scale * part[static_cast<Index>(k)];
}

void JointCoupler::scatter_add(const Side& s, const LocalMatrix& part, double scale,
                               MatrixOut out) {
  for (std::size_t j = 0; j < s.index.size(); ++j)
    for (std::size_t i = 0; i < s.index.size(); ++i)
      out(s.index[i], s.index[j]) += scale * part(static_cast<Index>(i), static_cast<Index>(j));
}

void JointCoupler::evaluate(const VectorView& q, double, VectorOut g) const {
  const double r = follower_.coordinate.value(gather(follower_, q)) -
                   ratio_ * leader_.coordinate.value(gather(leader_, q)) - offset_;
  g[0] = period_ > 0.0 ? std::remainder(r, period_) : r;
}

void JointCoupler::jacobian(const VectorView& q, double, MatrixOut G) const {
  G.setZero();
  for (const Side* s : {&follower_, &leader_}) {
    Local grad(static_cast<Index>(s->index.size()));
    s->coordinate.gradient(gather(*s, q), grad);
    for (std::size_t k = 0; k < s->index.size(); ++k)
      G(0, s->index[k]) += (s == &follower_ ? 1.0 : -ratio_) * grad[static_cast<Index>(k)];
  }
}

void JointCoupler::hessian_contract(const VectorView& q, double, const VectorView& mu,
                                    MatrixOut H) const {
  H.setZero();
  for (const Side* s : {&follower_, &leader_}) {
    const Index n = static_cast<Index>(s->index.size());
    LocalMatrix part = LocalMatrix::Zero(n, n);
    s->coordinate.add_hessian(gather(*s, q), 1.0, part);
    scatter_add(*s, part, (s == &follower_ ? 1.0 : -ratio_) * mu[0], H);
  }
}

bool JointCoupler::is_quadratic() const {
  return !follower_.coordinate.is_angle() && !leader_.coordinate.is_angle();
}

void JointCoupler::discrete_gradient(const VectorView& q1, const VectorView& q2, double,
                                     MatrixOut Gd) const {
  Gd.setZero();
  for (const Side* s : {&follower_, &leader_}) {
    Local part(static_cast<Index>(s->index.size()));
    s->coordinate.discrete_gradient(gather(*s, q1), gather(*s, q2), part);
    for (std::size_t k = 0; k < s->index.size(); ++k)
      Gd(0, s->index[k]) += (s == &follower_ ? 1.0 : -ratio_) * part[static_cast<Index>(k)];
  }
}

void JointCoupler::discrete_gradient_derivative(const VectorView& q1, const VectorView& q2, double,
                                                const VectorView& mu, MatrixOut H) const {
  H.setZero();
  for (const Side* s : {&follower_, &leader_}) {
    const Index n = static_cast<Index>(s->index.size());
    LocalMatrix part = LocalMatrix::Zero(n, n);
    s->coordinate.add_discrete_gradient_derivative(gather(*s, q1), gather(*s, q2), 1.0, part);
    scatter_add(*s, part, (s == &follower_ ? 1.0 : -ratio_) * mu[0], H);
  }
}

void JointCoupler::add_discrete_gradient_derivative_times(const VectorView& q1,
                                                          const VectorView& q2, double,
                                                          const VectorView& mu, const MatrixView& X,
                                                          MatrixOut Y) const {
  // Each side's rows of X and Y gathered, in blocks of at most kMaxJointLocal
  // columns (on the stack).
  for (const Side* s : {&follower_, &leader_}) {
    const Index n = static_cast<Index>(s->index.size());
    const double scale = (s == &follower_ ? 1.0 : -ratio_) * mu[0];
    const Local q1s = gather(*s, q1), q2s = gather(*s, q2);
    for (Index j0 = 0; j0 < X.cols(); j0 += kMaxJointLocal) {
      const Index m = std::min<Index>(kMaxJointLocal, X.cols() - j0);
      LocalMatrix Xs(n, m), Ys = LocalMatrix::Zero(n, m);
      for (Index i = 0; i < n; ++i)
        Xs.row(i) = X.row(s->index[static_cast<std::size_t>(i)]).segment(j0, m);
      s->coordinate.add_discrete_gradient_derivative_times(q1s, q2s, scale, Xs, Ys);
      for (Index i = 0; i < n; ++i)
        Y.row(s->index[static_cast<std::size_t>(i)]).segment(j0, m) += Ys.row(i);
    }
  }
}

void JointCoupler::acceleration_bias(const VectorView& q, const VectorView& v, double,
                                     VectorOut bias) const {
  // v^T (d2g/dq2) v, side by side (each side's Hessian acts on its own coordinates).
  double b = 0.0;
  for (const Side* s : {&follower_, &leader_}) {
    const Index n = static_cast<Index>(s->index.size());
    LocalMatrix part = LocalMatrix::Zero(n, n);
    s->coordinate.add_hessian(gather(*s, q), 1.0, part);
    const Local vs = gather(*s, v);
    b += (s == &follower_ ? 1.0 : -ratio_) * vs.dot(part * vs);
  }
  bias[0] = b;
}

}  // namespace hamilton

namespace hamilton {
namespace {

// `follower` and `leader`: joints listed before this one; `ratio` (default 1)
// and `offset` (default 0, in the follower's unit).
std::unique_ptr<Constraint> build_coupler(YamlMap& node, const std::string& name,
                                          const BuildContext& ctx) {
  const YamlField follower_field = node.required("follower");
  const Constraint& follower = ctx.bodies.joint(follower_field);
  const int fi = read_joint_coordinate(node, "follower_coordinate", follower, follower_field);
  const YamlField leader_field = node.required("leader");
  const Constraint& leader = ctx.bodies.joint(leader_field);
  const int li = read_joint_coordinate(node, "leader_coordinate", leader, leader_field);
  auto ratio_field = node.optional("ratio");
  const double ratio = ratio_field ? ratio_field->number() : 1.0;
  auto offset_field = node.optional("offset");
  const double offset = offset_field ? offset_field->number() : 0.0;  // rad or m
  return std::make_unique<JointCoupler>(name, follower, leader, ratio, offset, fi, li);
}

}  // namespace
}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(joint, coupler) {
  using namespace hamilton;
  ComponentType t;
  t.summary =
      "a gear or mimic: follower = ratio * leader + offset on two joint coordinates (1 row)";
  t.fields = {
      {"name", "", "", "the coupler's name"},
      {"follower", "", "", "a joint listed before it"},
      {"follower_coordinate", "", "its only coordinate", "which, when it has several"},
      {"leader", "", "", "a joint listed before it"},
      {"leader_coordinate", "", "its only coordinate", "which, when it has several"},
      {"ratio", "", "1", "follower units per leader unit"},
      {"offset", "rad or m", "0", "in the follower's unit"},
  };
  t.build_joint = build_coupler;
  t.urdf_mimic = UrdfMimic{[](const std::string& name, const Constraint& follower,
                              const Constraint& leader, double multiplier, double offset) {
    return std::make_unique<JointCoupler>(name, follower, leader, multiplier, offset);
  }};
  const std::string model =
      "bodies:\n"
      "  - {name: a, type: rigid_body, mass: 1, inertia: {ixx: 0.2, iyy: 0.3, izz: 0.4},\n"
      "     position: [0, 0, 0], orientation: {rpy: [0.1, 0.2, 0.3]}, angular_velocity: [0, 0, "
      "1]}\n"
      "  - {name: b, type: rigid_body, mass: 1, inertia: {ixx: 0.3, iyy: 0.2, izz: 0.4},\n"
      "     position: [1, 0, 0], orientation: {rpy: [-0.2, 0.1, ANGLE]}}\n"
      "joints:\n"
      "  - {name: ja, type: revolute, bodies: [world, a], anchor: [0, 0, 0], axis: [0, 0, 1]}\n"
      "  - {name: jb, type: cylindrical, bodies: [world, b], anchor: [1, 0, 0], axis: [-0.2, 0.3, "
      "1]}\n"
      "  - {name: tested, type: coupler, follower: jb, follower_coordinate: angle, leader: ja,\n"
      "     ratio: -0.5, offset: 0.1}\n";
  auto with_angle = [&](const char* angle) {
    std::string m = model;
    m.replace(m.find("ANGLE"), 5, angle);
    return m;
  };
  // Near the wrap of the follower's angle at +-pi (the coupler unwraps it).
  t.conformance = ConformanceFixture{
      {false, false, 0},
      {{"a revolute leading a cylindrical's angle", with_angle("0.7")},
       {"near-singular: the follower's angle next to pi", with_angle("3.1415"), 1e-4}}};
  return t;
}
