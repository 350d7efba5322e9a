#pragma once
// Model-file readers the effects share: time functions (constant, sine, ramp,
// table) for loads and prescribed motions, the two ends of a point-to-point
// effect, and the joint coordinate a joint element acts on. Fields are
// documented in docs/effects.md.
//
// Includes yaml-cpp (through model/component_registry.hpp): not installed.

#include <array>
#include <string>

#include "model/component_registry.hpp"
#include "point_pair.hpp"
#include "time_function.hpp"

namespace hamilton {

// A function map, {function: NAME, ...}. In the vector form (a whole load
// given as one map) the value-like fields (value, amplitude, offset, slope,
// saturation, table values) are 3-vectors, one entry per world component; in
// the scalar form (one component of a load) they are numbers. Times,
// frequency, phase and start are numbers in both.
TimeFunction3 read_function_map(const YamlField& field, bool vector_form);

// A load `value`: a list of three entries, each a number or a function map
// (scalar form), or one function map (vector form).
TimeFunction3 read_load(const YamlField& field);

// `bodies: [A, B]`, either of which may be `world`, with `point_A` and
// `point_B` in the body frame of each (or in world coordinates for `world`).
struct Ends {
  std::array<Attachment, 2> at;
  YamlField where;  // the `bodies` list
};
Ends read_attachments(YamlMap& node, const BuildContext& ctx);

// `joint: NAME` (a joint listed before) and, for a joint with several
// coordinates, `coordinate: NAME`.
struct JointTarget {
  const Constraint& joint;
  int coordinate;
  YamlField where;
};
JointTarget read_joint_target(YamlMap& node, const BuildContext& ctx);

// The bodies of the effects' conformance cases: two rigid bodies A and B in
// general poses, spinning, and a particle P.
inline constexpr const char* kEffectCaseBodies =
    "bodies:\n"
    "  - {name: A, type: rigid_body, mass: 1.1, centre_of_mass: [0.05, 0.1, -0.02],\n"
    "     inertia: {ixx: 0.3, iyy: 0.25, izz: 0.2, ixy: 0.02}, position: [0.1, 0.2, 0.3],\n"
    "     orientation: {rpy: [0.4, -0.3, 0.9]}, velocity: [0.1, 0, -0.2],\n"
    "     angular_velocity: [0.3, -0.5, 0.8]}\n"
    "  - {name: B, type: rigid_body, mass: 0.8, inertia: {ixx: 0.2, iyy: 0.3, izz: 0.15},\n"
    "     position: [0.6, -0.1, 0.5], orientation: {rpy: [-1.0, 0.5, 0.2]},\n"
    "     velocity: [0.2, 0.1, -0.3], angular_velocity: [-0.7, 0.2, 1.1]}\n"
    "  - {name: P, type: particle, mass: 0.7, position: [0.35, 0.05, 0.4], velocity: [0.1, 0.3, "
    "0]}\n";

// kEffectCaseBodies with a hinge (a revolute, world-A) and a slide (a
// cylindrical, A-B), for the cases of the elements on joint coordinates.
inline const std::string kJointElementCaseModel =
    std::string(kEffectCaseBodies) +
    "joints:\n"
    "  - {name: hinge, type: revolute, bodies: [world, A], anchor: [0, 0, 0.5], axis: [0.2, 0.1, "
    "1]}\n"
    "  - {name: slide, type: cylindrical, bodies: [A, B], anchor: [0.4, 0, 0.4], axis: [1, 0.3, "
    "-0.2]}\n";

}  // namespace hamilton
