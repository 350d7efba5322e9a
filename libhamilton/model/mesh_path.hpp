#pragma once
// Where a mesh file named in a model is: relative names start from the
// model file's folder, `package://PKG/rest` is looked up as PKG/rest in that
// folder, its parents and the folders of ROS_PACKAGE_PATH, and as rest in a
// folder named PKG among them; `file://` is a plain path.

#include <string>

namespace hamilton {

// The path found, or "" (the caller says so once and draws a placeholder).
std::string resolve_mesh_path(const std::string& name, const std::string& model_source);

// The one notice (info level) for a mesh that was not found: `name` as the
// model gave it, declared at `origin`, drawn as a box of the body's size.
void notice_missing_mesh(const std::string& name, const std::string& origin);

}  // namespace hamilton
