#include "surface_contact.hpp"

#include "contact_yaml.hpp"
#include "hamilton/errors.hpp"

namespace hamilton {

SurfaceContact::SurfaceContact(std::string name, const Body& body, const Vector3& point_B,
                               std::shared_ptr<const Surface> surface, double side,
                               double restitution)
    : Constraint(name, {&body}),
      on_(name, body, point_B, std::move(surface)),
      side_(side),
      restitution_(restitution) {
  if (side != 1.0 && side != -1.0)
    throw ModelError("joint '" + this->name() + "' (surface_contact): side must be +1 or -1");
  if (!(restitution >= 0.0 && restitution <= 1.0))
    throw ModelError("joint '" + this->name() +
                     "' (surface_contact): restitution must be in [0, 1] (got " +
                     std::to_string(restitution) + ")");
}

std::string SurfaceContact::row_label(int) const {
  return std::string(side_ > 0 ? "gap F >= 0 to " : "gap -F >= 0 to ") + surface().describe();
}

void SurfaceContact::evaluate(const VectorView& q, double t, VectorOut g) const {
  on_.evaluate(q, t, g);
  g *= side_;
}

void SurfaceContact::jacobian(const VectorView& q, double t, MatrixOut G) const {
  on_.jacobian(q, t, G);
  G *= side_;
}

void SurfaceContact::hessian_contract(const VectorView& q, double t, const VectorView& mu,
                                      MatrixOut H) const {
  on_.hessian_contract(q, t, mu, H);  // linear in mu: the side scales it
  H *= side_;
}

void SurfaceContact::discrete_gradient(const VectorView& q1, const VectorView& q2, double t,
                                       MatrixOut Gd) const {
  on_.discrete_gradient(q1, q2, t, Gd);
  Gd *= side_;
}

void SurfaceContact::discrete_gradient_derivative(const VectorView& q1, const VectorView& q2,
                                                  double t, const VectorView& mu,
                                                  MatrixOut H) const {
  on_.discrete_gradient_derivative(q1, q2, t, mu, H);
  H *= side_;
}

void SurfaceContact::acceleration_bias(const VectorView& q, const VectorView& v, double t,
                                       VectorOut bias) const {
  on_.acceleration_bias(q, v, t, bias);
  bias *= side_;
}

}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(joint, surface_contact) {
  using namespace hamilton;
  ComponentType t;
  t.summary =
      "a body point that cannot pass a surface fixed in the world (paraboloid, quadrics, torus, "
      "polynomial): a unilateral gap, frictionless, with Newton restitution at impacts (1 row)";
  t.fields = {
      {"name", "", "", "the contact's name"},
      {"body", "", "", "the body carrying the point"},
      {"point", "m", "[0, 0, 0]", "in the body's frame (a particle: its position)"},
      {"surface", "", "", "a surface map with its own type: (multibody-sim types lists them)"},
      {"side", "", "1",
       "1: the point stays where the surface's F >= 0 (inside the bowl z >= f), -1: where F <= 0"},
      restitution_field(),
  };
  t.build_joint = [](YamlMap& node, const std::string& name,
                     const BuildContext& ctx) -> std::unique_ptr<Constraint> {
    const Body& body = ctx.bodies.get(node.required("body"));
    const Vector3 point = body_point(node, "point", body);
    auto surface = ctx.registry.build_surface(node.required("surface"), ctx);
    double side = 1.0;
    if (auto f = node.optional("side")) {
      side = f->number();
      if (side != 1.0 && side != -1.0) f->fail("side must be 1 or -1");
    }
    const double e = read_restitution(node);
    return std::make_unique<SurfaceContact>(name, body, point, std::move(surface), side, e);
  };
  t.conformance = ConformanceFixture{
      {true, false, 0},
      {{"a particle over the bowl",
        "bodies:\n  - {name: p, type: particle, mass: 1, position: [0.3, -0.2, 0.4], velocity: "
        "[0.1, 0.5, -1]}\n"
        "joints:\n  - {name: tested, type: surface_contact, body: p, restitution: 1,\n"
        "     surface: {type: paraboloid, a: 1}}\n"},
       {"a rigid body's point inside an ellipsoid",
        "bodies:\n  - {name: r, type: rigid_body, mass: 1, inertia: {ixx: 0.1, iyy: 0.2, izz: "
        "0.25},\n"
        "     position: [0.2, 0.1, 0.1], orientation: {rpy: [0.5, 0.2, -0.4]}, angular_velocity: "
        "[1, 0, 0]}\n"
        "joints:\n  - {name: tested, type: surface_contact, body: r, point: [0.1, -0.2, 0.05], "
        "side: -1,\n"
        "     surface: {type: ellipsoid, a: 1.5, b: 1.0, c: 0.8}}\n"}}};
  return t;
}
