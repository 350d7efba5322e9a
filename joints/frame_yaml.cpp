#include "frame_yaml.hpp"

#include <algorithm>

#include "bodies/rigid_body.hpp"
#include "frame_joint.hpp"
#include "hamilton/errors.hpp"
#include "model/field_readers.hpp"

namespace hamilton {

namespace {

// One side of a joint: a body, or the world (nullptr).
const Body* read_side(const YamlField& entry, const BuildContext& ctx) {
  if (entry.is_word("world")) {
    for (const Body* b : ctx.bodies.all())
      if (b->name() == "world")
        entry.fail(
            "'world' names the ground in a joint, but a body is also called 'world'; "
            "rename that body");
    return nullptr;
  }
  return &ctx.bodies.get(entry);
}

}  // namespace

JointSides read_joint_sides(YamlMap& node, const BuildContext& ctx) {
  const YamlField list = node.required("bodies");
  if (!list.is_list() || list.node().size() != 2)
    list.fail("expected a list of two bodies [A, B] (either may be 'world'), got " +
              list.describe());
  const std::vector<YamlField> entries = list.list();
  const Body* A = read_side(entries[0], ctx);
  const Body* B = read_side(entries[1], ctx);
  if (!A && !B) list.fail("both sides are 'world'; at least one must be a body");
  if (A == B) list.fail("a joint needs two different bodies, got '" + A->name() + "' twice");
  return {A, B, list};
}

JointPoints read_joint_points(YamlMap& node) {
  JointPoints p;
  if (auto f = node.optional("point_A")) p.A = f->vector3();
  if (auto f = node.optional("point_B")) p.B = f->vector3();
  return p;
}

namespace {

// The pose a body had in the file, for anchors given in world coordinates.
// A body without extent has its frame at its position (its pose is not needed).
std::optional<Pose> initial_pose(const Body* b, const YamlField& where) {
  if (!b) return Pose{};  // the world
  if (!b->has_extent()) return std::nullopt;
  const auto* rigid = dynamic_cast<const RigidBody*>(b);
  if (!rigid || !rigid->initial_pose())
    where.fail("world coordinates need the initial pose of body '" + b->name() +
               "', which is not known here; give frame_A and frame_B in the bodies' frames");
  return rigid->initial_pose();
}

// A world frame X_WF expressed in a side's body frame: X_BF = X_WB^-1 X_WF.
FramePlacement in_body_frame(const Body* b, const Vector3& p_WF, const Matrix3& R_WF,
                             const YamlField& where) {
  const std::optional<Pose> X_WB = initial_pose(b, where);
  if (!X_WB) return {};  // a particle: its frame is its position
  return {X_WB->R_WB.transpose() * (p_WF - X_WB->p_WBo), X_WB->R_WB.transpose() * R_WF};
}

// `frame_A: {position: [3], orientation: ... | axis: [3]}` in the body's frame.
FramePlacement read_frame(const YamlField& field) {
  YamlMap m = field.map();
  FramePlacement X;
  if (auto p = m.optional("position")) X.p_BF = p->vector3();  // m
  X.R_BF = read_frame_orientation(m);
  m.finish();
  return X;
}

}  // namespace

JointFrames read_joint_frames(YamlMap& node, const BuildContext& ctx) {
  const JointSides s = read_joint_sides(node, ctx);
  JointFrames out{s.A, s.B, {}, {}};
  auto frame_A = node.optional("frame_A");
  auto frame_B = node.optional("frame_B");
  auto anchor = node.optional("anchor");
  const bool world_form = anchor || node.has("orientation") || node.has("axis");
  if (world_form && (frame_A || frame_B))
    (frame_A ? *frame_A : *frame_B)
        .fail(
            "give either frame_A/frame_B (in the bodies' frames) or anchor with axis or "
            "orientation (in world coordinates), not both");
  if (!world_form) {
    if (frame_A) out.X_AF = read_frame(*frame_A);
    if (frame_B) out.X_BM = read_frame(*frame_B);
    return out;
  }
  const YamlField anchor_field = anchor ? *anchor : node.required("anchor");  // or: missing
  const Vector3 p_WF = anchor_field.vector3();                                // m, world
  const Matrix3 R_WF = read_frame_orientation(node);
  out.X_AF = in_body_frame(s.A, p_WF, R_WF, anchor_field);
  out.X_BM = in_body_frame(s.B, p_WF, R_WF, anchor_field);
  return out;
}

std::optional<Vector3> initial_world_point(const Body* b, const Vector3& p) {
  if (!b) return p;
  const auto* rigid = dynamic_cast<const RigidBody*>(b);
  if (!rigid || !rigid->initial_pose()) return std::nullopt;
  return Vector3(rigid->initial_pose()->p_WBo + rigid->initial_pose()->R_WB * p);
}

int read_joint_coordinate(YamlMap& node, const char* key, const Constraint& joint,
                          const YamlField& joint_field) {
  const JointCoordinates* jc = joint_coordinates_of(joint);
  const auto* fj = dynamic_cast<const FrameJoint*>(&joint);
  std::vector<std::string> names, usable;
  std::vector<int> usable_index;
  for (int i = 0; jc && i < jc->joint_coordinate_count(); ++i) {
    names.push_back(jc->joint_coordinate_name(i));
    if (fj && fj->coordinate_form(i)) {
      usable.push_back(names.back());
      usable_index.push_back(i);
    }
  }
  const std::string what = "joint '" + joint.name() + "' (" + std::string(joint.type()) + ")";
  if (usable.empty())
    joint_field.fail(what +
                     " has no angle or displacement coordinate to act on; use a revolute, "
                     "prismatic, cylindrical, planar or in_plane_revolute joint");
  if (auto chosen = node.optional(key)) {
    const std::string name = chosen->choice(usable);
    return usable_index[static_cast<std::size_t>(std::find(usable.begin(), usable.end(), name) -
                                                 usable.begin())];
  }
  if (usable.size() > 1) {
    std::string list;
    for (const std::string& n : usable) list += (list.empty() ? "'" : ", '") + n + "'";
    joint_field.fail(what + " has " + std::to_string(usable.size()) + " coordinates (" + list +
                     "); say which with '" + key + "'");
  }
  return usable_index[0];
}

std::vector<FieldSpec> frame_joint_fields() {
  return {
      {"name", "", "", "the joint's name"},
      {"bodies", "", "", "[A, B]: two bodies, either may be 'world'"},
      {"frame_A", "m, rad", "body frame", "{position, orientation | axis}: frame F in A's frame"},
      {"frame_B", "m, rad", "body frame", "{position, orientation | axis}: frame M in B's frame"},
      {"anchor", "m", "frame_A/B",
       "instead of frame_A/frame_B: the frames' common origin in world at t = 0"},
      {"axis", "", "[0, 0, 1]", "with anchor: the frames' z axis in world"},
      {"orientation", "rad", "identity", "with anchor: the frames' orientation in world"},
  };
}

namespace {

// Two rigid bodies and a particle for the conformance cases: general
// orientations, off-axis centres of mass, spinning.
constexpr const char* kCaseBodies =
    "bodies:\n"
    "  - {name: A, type: rigid_body, mass: 1.1, centre_of_mass: [0.05, 0.1, -0.02],\n"
    "     inertia: {ixx: 0.3, iyy: 0.25, izz: 0.2, ixy: 0.02}, position: [0.1, 0.2, 0.3],\n"
    "     orientation: {rpy: [0.4, -0.3, 0.9]}, angular_velocity: [0.3, -0.5, 0.8]}\n"
    "  - {name: B, type: rigid_body, mass: 0.8, centre_of_mass: [-0.1, 0.02, 0.07],\n"
    "     inertia: {ixx: 0.2, iyy: 0.3, izz: 0.15, iyz: -0.01}, position: [0.6, -0.1, 0.5],\n"
    "     orientation: {rpy: [-1.0, 0.5, 0.2]}, velocity: [0.2, 0.1, -0.3],\n"
    "     angular_velocity: [-0.7, 0.2, 1.1]}\n"
    "  - {name: P, type: particle, mass: 0.7, position: [0.35, 0.05, 0.4], velocity: [0.1, 0.3, "
    "0]}\n"
    "  - {name: Q, type: particle, mass: 0.5, position: [0.35, 0.05, 0.4]}\n";

}  // namespace

std::vector<ConformanceCase> frame_joint_cases(const std::string& type, bool needs_axes,
                                               const std::string& extra) {
  // Appended piece by piece: on a chain of operator+ starting from this long
  // literal, GCC 12 at -O1 reports a false -Warray-bounds.
  auto joint_with = [&](const std::string& sides, const char* geometry) {
    std::string text = kCaseBodies;
    text += "joints:\n  - {name: tested, type: ";
    text += type;
    text += ", bodies: ";
    text += sides;
    text += geometry;
    text += extra;
    text += "}\n";
    return text;
  };
  auto joint = [&](const std::string& sides) {
    return joint_with(sides, ", anchor: [0.35, 0.05, 0.4], axis: [0.3, -0.5, 0.8]");
  };
  auto point_joint = [&](const std::string& sides) {  // a particle has no axes
    return joint_with(sides, ", anchor: [0.35, 0.05, 0.4]");
  };
  std::vector<ConformanceCase> out = {
      {"rigid-rigid", joint("[A, B]")},
      {"world-rigid", joint("[world, B]")},
      {"rigid-world", joint("[A, world]")},
  };
  if (!needs_axes) {
    out.push_back({"rigid-particle", point_joint("[A, P]"), 0.3, 0});
    out.push_back({"particle-particle", point_joint("[P, Q]"), 0.3, 0});
    out.push_back({"world-particle", point_joint("[world, P]"), 0.3, 0});
  }
  return out;
}

}  // namespace hamilton
