#include "load_model.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "hamilton/errors.hpp"
#include "yaml_loader.hpp"

namespace hamilton {

Model load_model(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".yaml" || ext == ".yml") return load_yaml_model(path);
  if (ext == ".urdf")
    throw ModelFileError(path, 0, 0, "",
                         "URDF import is not available yet; describe the model in YAML "
                         "(docs/model-format.md)");
  const std::string what =
      ext.empty() ? std::string("has no extension") : "has the unknown extension '" + ext + "'";
  throw ModelFileError(path, 0, 0, "",
                       "cannot tell the model format: the file " + what +
                           " (expected .yaml or .yml; .urdf is planned)");
}

}  // namespace hamilton
