#include "sphere_contact.hpp"

#include <cmath>
#include <sstream>

#include "contact_yaml.hpp"
#include "frame_yaml.hpp"
#include "hamilton/errors.hpp"

namespace hamilton {

namespace {
FramePlacement at(const Vector3& p) { return {p, Matrix3::Identity()}; }

double checked_reach(const std::string& name, double r_A, double r_B, double e) {
  std::ostringstream why;
  if (!(std::isfinite(r_A) && std::isfinite(r_B) && r_A >= 0.0 && r_B >= 0.0 && r_A + r_B > 0.0))
    why << "the radii must be >= 0 m with a positive sum (got " << r_A << ", " << r_B << ")";
  else if (!(e >= 0.0 && e <= 1.0))
    why << "restitution must be in [0, 1] (got " << e << ")";
  if (!why.str().empty()) throw ModelError("joint '" + name + "' (sphere_contact): " + why.str());
  return r_A + r_B;
}
}  // namespace

SphereContact::SphereContact(std::string name, const Body* body_A, const Vector3& centre_A,
                             double radius_A, const Body* body_B, const Vector3& centre_B,
                             double radius_B, double restitution)
    : FrameJoint(name, "sphere_contact", body_A, at(centre_A), body_B, at(centre_B), false),
      reach_(checked_reach(name, radius_A, radius_B, restitution)),
      restitution_(restitution) {
  const AffineMap d = separation();
  add_row(d, d, reach_ * reach_, "squared distance of the centres - (r_A + r_B)^2");
}

}  // namespace hamilton

namespace hamilton {
namespace {

std::unique_ptr<Constraint> build_sphere_contact(YamlMap& node, const std::string& name,
                                                 const BuildContext& ctx) {
  const JointSides s = read_joint_sides(node, ctx);
  const auto [point_A, point_B] = read_joint_points(node);  // body frames, m
  auto radius = [&](const char* key) {
    double r = 0.0;
    if (auto f = node.optional(key)) {
      r = f->number();
      if (!(r >= 0.0)) f->fail("the radius must be >= 0 m");
    }
    return r;
  };
  const double r_A = radius("radius_A"), r_B = radius("radius_B");
  if (!(r_A + r_B > 0.0)) s.where.fail("give 'radius_A' or 'radius_B' (m): both are 0");
  return std::make_unique<SphereContact>(name, s.A, point_A, r_A, s.B, point_B, r_B,
                                         read_restitution(node));
}

}  // namespace
}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(joint, sphere_contact) {
  using namespace hamilton;
  ComponentType t;
  t.summary =
      "a sphere on one body that cannot pass into a sphere on another (or the world): a "
      "unilateral gap on the centres' distance, frictionless, with Newton restitution at "
      "impacts (1 row)";
  t.fields = {
      {"name", "", "", "the contact's name"},
      {"bodies", "", "", "[A, B]: two bodies, either may be 'world'"},
      {"point_A", "m", "[0, 0, 0]", "the centre of A's sphere, in A's frame (world for 'world')"},
      {"point_B", "m", "[0, 0, 0]", "the centre of B's sphere, in B's frame"},
      {"radius_A", "m", "0", "A's sphere (0: a point)"},
      {"radius_B", "m", "0", "B's sphere (0: a point); radius_A + radius_B > 0"},
      restitution_field(),
  };
  t.build_joint = build_sphere_contact;
  const std::string bodies =
      "bodies:\n"
      "  - {name: A, type: rigid_body, mass: 1.1, inertia: {ixx: 0.3, iyy: 0.25, izz: 0.2},\n"
      "     position: [0.1, 0.2, 0.3], orientation: {rpy: [0.4, -0.3, 0.9]},\n"
      "     angular_velocity: [0.3, -0.5, 0.8]}\n"
      "  - {name: P, type: particle, mass: 0.7, position: [0.5, -0.3, 0.9], velocity: [0.1, 0.3, "
      "0]}\n"
      "joints:\n";
  t.conformance = ConformanceFixture{
      {true, true, 0},
      {{"rigid-particle", bodies + "  - {name: tested, type: sphere_contact, bodies: [A, P], "
                                   "point_A: [0.1, 0.2, -0.1], radius_A: 0.2, radius_B: 0.1, "
                                   "restitution: 1}\n"},
       {"world-rigid", bodies + "  - {name: tested, type: sphere_contact, bodies: [world, A], "
                                "point_A: [0.3, 0, -0.4], radius_A: 0.3, point_B: [0, 0.1, 0.2], "
                                "radius_B: 0.05}\n"},
       {"particle-world, touching",
        bodies + "  - {name: tested, type: sphere_contact, bodies: [P, world], point_B: [0.5, "
                 "-0.3, 0.4], radius_A: 0.25, radius_B: 0.25, restitution: 0.5}\n"}}};
  return t;
}
