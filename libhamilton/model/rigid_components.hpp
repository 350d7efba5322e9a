#pragma once
// Model-file builders for the director rigid body and the standard joint
// library (docs/rigid-bodies-and-joints.md):
//
//   bodies:  rigid_body
//   joints:  spherical, revolute, in_plane_revolute, universal, prismatic,
//            cylindrical, planar, fixed, distance, coupler
//
// Each reads its fields through YamlMap, so unknown keys, wrong types and
// bad values are reported as FILE:LINE:COLUMN: FIELD: reason.

namespace hamilton {

class ComponentRegistry;
class Constraint;
class YamlField;
class YamlMap;

// The index of the joint coordinate an element acts on: the optional string
// field `key` of `node` names it (joint_coordinate_name); without it, the
// joint's only coordinate. `joint_field` is where the joint was named, for
// errors (a joint without coordinates, or with several and no `key`).
int read_joint_coordinate(YamlMap& node, const char* key, const Constraint& joint,
                          const YamlField& joint_field);

// Adds the types above to `r` (throws std::logic_error if one is already there).
void register_rigid_components(ComponentRegistry& r);

}  // namespace hamilton
