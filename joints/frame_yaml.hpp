#pragma once
// Model-file readers of the joints: the two sides of a joint (a body or the
// world), its frames (in the bodies' frames, or an anchor and axis in world
// coordinates at the initial configuration), a joint coordinate another
// element acts on; and the descriptor pieces every frame joint shares (its
// fields, its conformance cases, its builder).
//
// Includes yaml-cpp (through model/yaml_reader.hpp): for builders only, not
// installed.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "frame.hpp"
#include "model/component_registry.hpp"

namespace hamilton {

// Where body point p (body frame; world coordinates for the world, b ==
// nullptr) was at t = 0 according to the model file: known for the world and
// for rigid bodies (their initial pose), not for other bodies.
std::optional<Vector3> initial_world_point(const Body* b, const Vector3& p);

// The index of the joint coordinate an element acts on: the optional string
// field `key` of `node` names it (joint_coordinate_name); without it, the
// joint's only coordinate. `joint_field` is where the joint was named, for
// errors (a joint without coordinates, or with several and no `key`).
int read_joint_coordinate(YamlMap& node, const char* key, const Constraint& joint,
                          const YamlField& joint_field);

// `bodies: [A, B]`, either of which may be `world` (nullptr); not both, not twice the same.
struct JointSides {
  const Body* A;
  const Body* B;
  YamlField where;  // the `bodies` list, for messages
};
JointSides read_joint_sides(YamlMap& node, const BuildContext& ctx);

// A two-point joint's `point_A` and `point_B` (m), each in its side's frame
// (world coordinates for the world), [0, 0, 0] when absent.
struct JointPoints {
  Vector3 A = Vector3::Zero(), B = Vector3::Zero();
};
JointPoints read_joint_points(YamlMap& node);

// The two sides and their frames: `frame_A` / `frame_B` (each in its body's
// frame, default the body frame), or `anchor` with `orientation` or `axis`
// in world coordinates at the initial configuration.
struct JointFrames {
  const Body* A;
  const Body* B;
  FramePlacement X_AF, X_BM;
};
JointFrames read_joint_frames(YamlMap& node, const BuildContext& ctx);

// The fields read_joint_frames() reads, for a descriptor.
std::vector<FieldSpec> frame_joint_fields();

// Conformance cases of a joint between two frames: rigid-rigid, world-rigid
// and rigid-world, plus (without `needs_axes`) the particle pairings. `extra`
// is appended to the joint's entry (", pitch: 0.1").
std::vector<ConformanceCase> frame_joint_cases(const std::string& type, bool needs_axes,
                                               const std::string& extra = "");

// The descriptor of joint type `type` built from two frames by
// J(name, A, X_AF, B, X_BM); `needs_axes`: refuses a particle side.
template <class J>
ComponentType frame_joint_type(const std::string& type, std::string summary,
                               ConformanceClaims claims, bool needs_axes,
                               std::vector<std::string> urdf_types = {}) {
  ComponentType t;
  t.summary = std::move(summary);
  t.fields = frame_joint_fields();
  t.build_joint = [](YamlMap& node, const std::string& name,
                     const BuildContext& ctx) -> std::unique_ptr<Constraint> {
    const JointFrames f = read_joint_frames(node, ctx);
    return std::make_unique<J>(name, f.A, f.X_AF, f.B, f.X_BM);
  };
  if (!urdf_types.empty())
    t.urdf =
        UrdfMapping{std::move(urdf_types),
                    [](const std::string& name, const Body* A, const FramePlacement& X_AF,
                       const Body* B, const FramePlacement& X_BM) -> std::unique_ptr<Constraint> {
                      return std::make_unique<J>(name, A, X_AF, B, X_BM);
                    }};
  t.conformance = ConformanceFixture{claims, frame_joint_cases(type, needs_axes)};
  return t;
}

}  // namespace hamilton
