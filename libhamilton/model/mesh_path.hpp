#pragma once
// Where a mesh file named in a model is: relative names start from the
// model file's folder, `package://PKG/rest` is looked up as PKG/rest in that
// folder, its parents and the folders of ROS_PACKAGE_PATH, and as rest in a
// folder named PKG among them; `file://` is a plain path.

#include <string>

namespace hamilton {

// The path found, or "" (the player says so once and draws a placeholder).
std::string resolve_mesh_path(const std::string& name, const std::string& model_source);

}  // namespace hamilton
