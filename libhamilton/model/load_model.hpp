#pragma once
// Loads a model file of any supported format, chosen by its extension:
// .yaml and .yml are the native format; .urdf goes to the URDF importer
// (urdf_loader.hpp). Throws ModelFileError naming the file otherwise.

#include <string>

#include "model.hpp"

namespace hamilton {

Model load_model(const std::string& path);

}  // namespace hamilton
