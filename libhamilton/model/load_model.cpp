#include "load_model.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "hamilton/errors.hpp"
#include "urdf_loader.hpp"
#include "yaml_loader.hpp"

namespace hamilton {

Model load_model(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".yaml" || ext == ".yml") return load_yaml_model(path);
  if (ext == ".urdf") return load_urdf_model(path);
  const std::string what =
      ext.empty() ? std::string("has no extension") : "has the unknown extension '" + ext + "'";
  throw ModelFileError(
      path, 0, 0, "",
      "cannot tell the model format: the file " + what + " (expected .yaml, .yml or .urdf)");
}

}  // namespace hamilton
