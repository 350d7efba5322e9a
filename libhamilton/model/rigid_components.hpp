#pragma once
// Model-file builders for the director rigid body and the standard joint
// library (docs/rigid-bodies-and-joints.md):
//
//   bodies:  rigid_body
//   joints:  spherical, revolute, in_plane_revolute, universal, prismatic,
//            cylindrical, planar, fixed, distance
//
// Each reads its fields through YamlMap, so unknown keys, wrong types and
// bad values are reported as FILE:LINE:COLUMN: FIELD: reason.

namespace hamilton {

class ComponentRegistry;

// Adds the types above to `r` (throws std::logic_error if one is already there).
void register_rigid_components(ComponentRegistry& r);

}  // namespace hamilton
