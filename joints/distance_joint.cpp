#include "distance_joint.hpp"

#include <cmath>
#include <sstream>

#include "frame_yaml.hpp"
#include "hamilton/errors.hpp"

namespace hamilton {

namespace {
FramePlacement at(const Vector3& p) { return {p, Matrix3::Identity()}; }

double checked_length(const std::string& name, double length) {
  if (!(std::isfinite(length) && length > 0.0)) {
    std::ostringstream s;
    s << "joint '" << name << "' (distance): length must be positive and finite (got " << length
      << " m); for coincident points use a spherical joint";
    throw ModelError(s.str());
  }
  return length;
}
}  // namespace

DistanceJoint::DistanceJoint(std::string name, const Body* body_A, const Vector3& point_A,
                             const Body* body_B, const Vector3& point_B, double length)
    : FrameJoint(name, "distance", body_A, at(point_A), body_B, at(point_B), false),
      length_(checked_length(name, length)) {
  const AffineMap r = separation();
  add_row(r, r, length_ * length_, "squared distance - L^2");
}

}  // namespace hamilton

namespace hamilton {
namespace {

std::unique_ptr<Constraint> build_distance(YamlMap& node, const std::string& name,
                                           const BuildContext& ctx) {
  const JointSides s = read_joint_sides(node, ctx);
  const auto [point_A, point_B] = read_joint_points(node);  // body frames, m
  double length = 0.0;                                      // m
  if (auto f = node.optional("length")) {
    length = f->positive_number();
  } else {
    // The initial distance, from the poses the file gave.
    auto world_point = [&](const Body* b, const Vector3& p) {
      const std::optional<Vector3> x = initial_world_point(b, p);
      if (!x)
        s.where.fail(
            "give 'length': the initial distance is known only for rigid bodies and "
            "the world, and body '" +
            b->name() + "' is a " + std::string(b->type()));
      return *x;
    };
    length = (world_point(s.B, point_B) - world_point(s.A, point_A)).norm();
    if (!(length > 0.0))
      s.where.fail(
          "the two points coincide initially, so the default length is 0; give "
          "'length', or use a spherical joint");
  }
  return std::make_unique<DistanceJoint>(name, s.A, point_A, s.B, point_B, length);
}

}  // namespace
}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(joint, distance) {
  using namespace hamilton;
  ComponentType t;
  t.summary = "a massless rod: two body points keep their distance (1 row)";
  t.fields = {
      {"name", "", "", "the joint's name"},
      {"bodies", "", "", "[A, B]: two bodies, either may be 'world'"},
      {"point_A", "m", "[0, 0, 0]", "on A, in A's frame (world coordinates for 'world')"},
      {"point_B", "m", "[0, 0, 0]", "on B, in B's frame"},
      {"length", "m", "the initial distance", "positive"},
  };
  t.build_joint = build_distance;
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
      {{"rigid-particle", bodies + "  - {name: tested, type: distance, bodies: [A, P], point_A: "
                                   "[0.1, 0.2, -0.1], length: 0.9}\n"},
       {"world-rigid", bodies + "  - {name: tested, type: distance, bodies: [world, A], point_A: "
                                "[0.3, 0, 0.1], point_B: [0, 0.1, 0.2]}\n"},
       {"world-particle",
        bodies + "  - {name: tested, type: distance, bodies: [world, P], length: 0.4}\n"}}};
  return t;
}
