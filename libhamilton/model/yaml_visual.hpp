#pragma once
// A body's `visual:` list in a model file (docs/model-format.md, "Geometry"):
//
//   visual:
//     - {type: box, size: [0.3, 0.02, 0.02], position: [0.15, 0, 0], colour: [0.8, 0.3, 0.2]}
//     - {type: sphere, radius: 0.05}
//     - {type: cylinder, radius: 0.01, length: 0.3, rpy: [0, 1.5708, 0]}   # along its z
//     - {type: capsule, radius: 0.01, length: 0.3, axis: [1, 0, 0]}       # z along the axis
//     - {type: mesh, file: meshes/part.stl, scale: 0.001}
//
// Internal to hamilton_model (includes yaml-cpp through yaml_reader.hpp).

#include <vector>

#include "geometry.hpp"
#include "yaml_reader.hpp"

namespace hamilton {

// Mesh files are resolved against the folder of `model_source`; a missing
// one is no error (the player draws a box and says so).
std::vector<Visual> read_visuals(const YamlField& field, const std::string& model_source);

}  // namespace hamilton
