#pragma once
// The `include:` block of a YAML model (docs/model-format.md): a URDF robot
// that the rest of the file adds to. The robot's bodies, joints and gravity
// come first in the System; the file's own bodies, joints (loop closures,
// surface contacts) and effects (springs, dampers, loads) follow and may name
// the robot's links. The include also says what URDF cannot: initial joint
// positions and rates, gravity on or off, fixed-joint merging.
//
// Internal to hamilton_model (includes yaml-cpp through yaml_reader.hpp).

#include <map>
#include <string>

#include "hamilton/system.hpp"
#include "urdf_loader.hpp"
#include "yaml_reader.hpp"

namespace hamilton {

struct IncludedRobot {
  std::string file;     // the URDF path as opened (relative to the YAML file's folder)
  UrdfOptions options;  // as the include set them
  UrdfRobot robot;
};

// Reads `include:` (a map) and adds the robot to `system`. `model_source`
// is the YAML file, whose folder relative URDF paths start from. Errors in
// the block are at its fields; errors inside the URDF at the URDF's lines.
IncludedRobot include_urdf(const YamlField& include, const std::string& model_source,
                           System& system);

// Why a name is not a body of the model although the robot has a link so
// called (merged into another body by a fixed joint): link -> reason.
std::map<std::string, std::string> merged_link_notes(const IncludedRobot& included);

}  // namespace hamilton
