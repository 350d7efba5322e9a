#pragma once
// A model file with its bilateral rows only: joint limits (on by default for
// URDF robots, `include: {joint_limits: true}` in a model file) switched off,
// for tests of steps that take no unilateral rows (the reduced step).

#include <fstream>
#include <iterator>
#include <string>

#include "model/load_model.hpp"
#include "model/urdf_loader.hpp"
#include "model/yaml_loader.hpp"

namespace hamilton {

inline Model bilateral_model(const std::string& file) {
  if (file.ends_with(".urdf")) {
    UrdfOptions o;
    o.joint_limits = false;
    return load_urdf_model(file, o);
  }
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string on = "joint_limits: true";
  const auto at = text.find(on);
  if (at == std::string::npos) return load_model(file);
  text.replace(at, on.size(), "joint_limits: false");
  return load_yaml_model_from_string(text, file);
}

}  // namespace hamilton
