#pragma once
// Readers of the field shapes several component types share: initial
// vectors with `free` entries, orientations and axes, matrices, non-negative
// parameters, body points. Each fails at the field with the reason.
//
// Includes yaml-cpp (through yaml_reader.hpp): for component builders only.

#include <optional>
#include <vector>

#include "hamilton/types.hpp"
#include "yaml_reader.hpp"

namespace hamilton {

class Body;

// An initial position or velocity [x, y, z]: each entry a number or `free`
// (then 0 in `values` and its location in `free`).
void read_initial_vector3(const YamlField& field, Eigen::Ref<Vector> values,
                          std::vector<std::optional<FieldLocation>>& free);

// A 3x3 matrix as a list of three rows of three numbers.
Matrix3 read_matrix3(const YamlField& field);

// `{rpy: [r, p, y]} | {axis_angle: {axis: [3], angle: a}} | {matrix: 3x3}` (rad).
Matrix3 read_orientation(const YamlField& field);

// An axis: any nonzero vector.
Vector3 read_axis(const YamlField& field);

// The orientation of a frame map: `orientation:` or `axis:` (its z), not both;
// the identity without either.
Matrix3 read_frame_orientation(YamlMap& m);

// A number >= 0, in `unit` (for the message).
double non_negative(const YamlField& f, const char* unit);

// The 3-vector at `key`, or `fallback` without it.
Vector3 vector_or(YamlMap& node, const char* key, const Vector3& fallback);

// A body point in the body frame (default the origin); a body without extent
// (a particle) only has [0, 0, 0].
Vector3 body_point(YamlMap& node, const char* key, const Body& body);

}  // namespace hamilton
