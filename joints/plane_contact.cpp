#include "plane_contact.hpp"

#include <cmath>

#include "hamilton/errors.hpp"
#include "model/component_registry.hpp"
#include "model/field_readers.hpp"

namespace hamilton {

PlaneContact::PlaneContact(std::string name, const Body& body, const Vector3& centre_B,
                           double radius, const Vector3& plane_point, const Vector3& normal,
                           double restitution)
    : Constraint(std::move(name), {&body}), restitution_(restitution) {
  if (!(normal.norm() > 0.0))
    throw ModelError("joint '" + this->name() + "' (plane_contact): the normal is zero");
  if (!(radius >= 0.0))
    throw ModelError("joint '" + this->name() + "' (plane_contact): the radius must be >= 0");
  if (!(restitution >= 0.0 && restitution <= 1.0))
    throw ModelError("joint '" + this->name() +
                     "' (plane_contact): restitution must be in [0, 1] (got " +
                     std::to_string(restitution) + ")");
  const Vector3 n = normal.normalized();
  gradient_ = (n.transpose() * body.point_map(centre_B)).transpose();
  offset_ = -n.dot(plane_point) - radius;
}

void PlaneContact::evaluate(const VectorView& q, double, VectorOut g) const {
  g[0] = gradient_.dot(q) + offset_;
}

void PlaneContact::jacobian(const VectorView&, double, MatrixOut G) const {
  G.row(0) = gradient_.transpose();
}

void PlaneContact::hessian_contract(const VectorView&, double, const VectorView&,
                                    MatrixOut H) const {
  H.setZero();
}

}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(joint, plane_contact) {
  using namespace hamilton;
  ComponentType t;
  t.summary =
      "a sphere (or point) on a body that cannot pass a plane fixed in the world: a "
      "unilateral gap, frictionless, with Newton restitution at impacts (1 row)";
  t.fields = {
      {"name", "", "", "the contact's name"},
      {"body", "", "", "the body carrying the sphere"},
      {"point", "m", "[0, 0, 0]", "the sphere's centre in the body's frame"},
      {"radius", "m", "0", "the sphere's radius (0: a point)"},
      {"plane_point", "m", "[0, 0, 0]", "a point of the plane, world"},
      {"normal", "", "[0, 0, 1]", "the plane's normal, towards the side the sphere stays on"},
      {"restitution", "", "0",
       "Newton's coefficient e in [0, 1]: the normal velocity after an impact is -e times that "
       "before (1: elastic, energy kept exactly; 0: plastic)"},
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
    double e = 0.0;
    if (auto f = node.optional("restitution")) {
      e = f->number();
      if (!(e >= 0.0 && e <= 1.0)) f->fail("restitution must be in [0, 1]");
    }
    return std::make_unique<PlaneContact>(name, body, point, radius, plane_point, normal, e);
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
        "     plane_point: [0, 0, -0.2], normal: [0.1, -0.3, 1]}\n"}}};
  return t;
}
