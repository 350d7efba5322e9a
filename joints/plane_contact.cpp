#include "plane_contact.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "contact_yaml.hpp"
#include "hamilton/errors.hpp"

namespace hamilton {

PlaneContact::PlaneContact(std::string name, const Body& body, const Vector3& centre_B,
                           double radius, const Vector3& plane_point, const Vector3& normal,
                           double restitution, double friction)
    : Constraint(std::move(name), {&body}), restitution_(restitution), friction_(friction) {
  if (!(normal.norm() > 0.0))
    throw ModelError("joint '" + this->name() + "' (plane_contact): the normal is zero");
  if (!(radius >= 0.0))
    throw ModelError("joint '" + this->name() + "' (plane_contact): the radius must be >= 0");
  if (!(restitution >= 0.0 && restitution <= 1.0))
    throw ModelError("joint '" + this->name() +
                     "' (plane_contact): restitution must be in [0, 1] (got " +
                     std::to_string(restitution) + ")");
  if (!(friction >= 0.0))
    throw ModelError("joint '" + this->name() + "' (plane_contact): friction must be >= 0");
  const Vector3 n = normal.normalized();
  // Two unit tangents: t_1 from the world axis least aligned with n.
  Eigen::Index least = 0;
  n.cwiseAbs().minCoeff(&least);
  const Vector3 axis = Vector3::Unit(least);
  const Vector3 t1 = (axis - axis.dot(n) * n).normalized();
  const Vector3 t2 = n.cross(t1);
  const Matrix B = body.point_map(centre_B);
  gradient_.resize(rows(), B.cols());
  gradient_.row(0) = n.transpose() * B;
  if (friction > 0.0) {
    gradient_.row(1) = t1.transpose() * B;
    gradient_.row(2) = t2.transpose() * B;
  }
  offset_ = -n.dot(plane_point) - radius;
  if (friction > 0.0 && radius > 0.0 && body.has_extent())
    for (int j = 0; j < 3; ++j) {
      const Matrix D = body.direction_map(Vector3::Unit(j));
      RollingTerm term{n.transpose() * D, Matrix(2, D.cols())};
      term.t_D.row(0) = radius * t1.transpose() * D;
      term.t_D.row(1) = radius * t2.transpose() * D;
      rolling_.push_back(std::move(term));
    }
}

void PlaneContact::velocity_map(const VectorView& q, MatrixOut W) const {
  W = gradient_.bottomRows(2);
  for (const RollingTerm& term : rolling_) W.noalias() -= term.n_D.row(0).dot(q) * term.t_D;
}

void PlaneContact::rolling_slip(const VectorView& q1, const VectorView& q2, VectorOut s,
                                MatrixOut dS) const {
  // s = W(qm) dq; W is affine in q, so ds/dq2 = W(qm) + (dW/dq2) dq with
  // dW/dq2 = -(1/2) sum_j (r t_k^T D_j) (n^T D_j).
  const Local qm = 0.5 * (q1 + q2), dq = q2 - q1;
  velocity_map(qm, dS);
  s.noalias() = dS * dq;
  for (const RollingTerm& term : rolling_) {
    const Eigen::Vector2d t_D_dq = term.t_D * dq;
    dS.noalias() -= 0.5 * t_D_dq * term.n_D;
  }
}

double PlaneContact::step_work(const VectorView& q1, const VectorView& q2, double t1, double h,
                               const VectorView& lm, VectorOut scratch) const {
  if (!rolls()) return Constraint::step_work(q1, q2, t1, h, lm, scratch);
  Eigen::Vector2d s;
  RowPair dS(2, q1.size());
  rolling_slip(q1, q2, s, dS);
  return -lm[0] * gradient_.row(0).dot(q2 - q1) - lm.tail<2>().dot(s);
}

std::string PlaneContact::row_label(int r) const {
  return r == 0 ? "gap to the plane" : r == 1 ? "tangent 1 (friction)" : "tangent 2 (friction)";
}

void PlaneContact::evaluate(const VectorView& q, double, VectorOut g) const {
  g.noalias() = gradient_ * q;
  g[0] += offset_;
}

void PlaneContact::jacobian(const VectorView& q, double, MatrixOut G) const {
  G = gradient_;
  if (rolls()) velocity_map(q, G.bottomRows(2));
}

void PlaneContact::hessian_contract(const VectorView&, double, const VectorView& mu,
                                    MatrixOut H) const {
  // Rolling: d(W^T mu_t)/dq = -sum_j (r D_j^T t_k mu_k) (n^T D_j), constant.
  H.setZero();
  for (const RollingTerm& term : rolling_) {
    const Local t_D_mu = term.t_D.transpose() * mu.tail<2>();
    H.noalias() -= t_D_mu * term.n_D;
  }
}

}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(joint, plane_contact) {
  using namespace hamilton;
  ComponentType t;
  t.summary =
      "a sphere (or point) on a body that cannot pass a plane fixed in the world: a "
      "unilateral gap with Newton restitution at impacts (1 row), and optionally Coulomb "
      "friction (2 tangential rows more)";
  t.fields = {
      {"name", "", "", "the contact's name"},
      {"body", "", "", "the body carrying the sphere"},
      {"point", "m", "[0, 0, 0]", "the sphere's centre in the body's frame"},
      {"radius", "m", "0", "the sphere's radius (0: a point)"},
      {"plane_point", "m", "[0, 0, 0]", "a point of the plane, world"},
      {"normal", "", "[0, 0, 1]", "the plane's normal, towards the side the sphere stays on"},
      restitution_field(),
      {"friction", "", "0",
       "Coulomb's coefficient mu >= 0 (sticking while the tangential force is within mu times "
       "the normal force, sliding against mu times it otherwise; adds two tangential rows; a "
       "sphere, radius > 0, on a rotating body rolls while it sticks)"},
  };
  t.build_joint = [](YamlMap& node, const std::string& name,
                     const BuildContext& ctx) -> std::unique_ptr<Constraint> {
    const Body& body = ctx.bodies.get(node.required("body"));
    const Vector3 point = body_point(node, "point", body);
    double radius = 0.0;
    if (auto f = node.optional("radius")) {
      radius = f->number();
      if (radius < 0.0) f->fail("the radius must be >= 0 m");
    }
    const Vector3 plane_point = vector_or(node, "plane_point", Vector3::Zero());
    Vector3 normal = Vector3::UnitZ();
    if (auto f = node.optional("normal")) {
      normal = f->vector3();
      if (!(normal.norm() > 0.0)) f->fail("the normal must not be zero");
    }
    const double e = read_restitution(node);
    double mu = 0.0;
    if (auto f = node.optional("friction")) {
      mu = f->number();
      if (!(mu >= 0.0)) f->fail("friction must be >= 0");
    }
    return std::make_unique<PlaneContact>(name, body, point, radius, plane_point, normal, e, mu);
  };
  t.conformance = ConformanceFixture{
      {true, true, 0},
      {{"a particle above the ground",
        "bodies:\n  - {name: p, type: particle, mass: 1, position: [0.3, -0.2, 0.4], velocity: "
        "[0.1, 0.5, -1]}\n"
        "joints:\n  - {name: tested, type: plane_contact, body: p, radius: 0.1, restitution: "
        "0.5}\n"},
       {"a rigid body's sphere over a tilted plane",
        "bodies:\n  - {name: r, type: rigid_body, mass: 1, inertia: {ixx: 0.1, iyy: 0.2, izz: "
        "0.25},\n"
        "     position: [0.2, 0.1, 0.5], orientation: {rpy: [0.5, 0.2, -0.4]}, angular_velocity: "
        "[1, 0, 0]}\n"
        "joints:\n  - {name: tested, type: plane_contact, body: r, point: [0.1, -0.2, 0.05], "
        "radius: 0.05,\n"
        "     plane_point: [0, 0, -0.2], normal: [0.1, -0.3, 1]}\n"},
       {"a rigid body's corner with friction on a tilted plane",
        "bodies:\n  - {name: r, type: rigid_body, mass: 1, inertia: {ixx: 0.1, iyy: 0.2, izz: "
        "0.25},\n"
        "     position: [0.2, 0.1, 0.5], orientation: {rpy: [0.5, 0.2, -0.4]}, angular_velocity: "
        "[1, 0, 0]}\n"
        "joints:\n  - {name: tested, type: plane_contact, body: r, point: [0.1, -0.2, 0.05], "
        "friction: 0.4,\n"
        "     plane_point: [0, 0, -0.2], normal: [0.1, -0.3, 1]}\n"},
       {"a rigid sphere rolling on a tilted plane (friction: slip rows)",
        "bodies:\n  - {name: r, type: rigid_body, mass: 1, inertia: {ixx: 0.1, iyy: 0.2, izz: "
        "0.25},\n"
        "     position: [0.2, 0.1, 0.5], orientation: {rpy: [0.5, 0.2, -0.4]}, angular_velocity: "
        "[1, 0, 0]}\n"
        "joints:\n  - {name: tested, type: plane_contact, body: r, radius: 0.1, friction: 0.4,\n"
        "     plane_point: [0, 0, -0.2], normal: [0.1, -0.3, 1]}\n"}}};
  return t;
}
