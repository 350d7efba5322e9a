#pragma once
// The native model format, YAML (docs/model-format.md). The loader builds
// the finalized System, the initial state made consistent with the
// constraints, and the simulation settings. Every problem in the file is a
// ModelFileError "FILE:LINE:COLUMN: FIELD: reason".

#include <string>

#include "model.hpp"

namespace hamilton {

class ComponentRegistry;
class YamlField;

Model load_yaml_model(const std::string& path);
/// `display_name` stands for the file in messages and in Model::source.
Model load_yaml_model_from_string(const std::string& text, const std::string& display_name);
/// With component types beyond the built-in ones (see component_registry.hpp).
Model load_yaml_model_from_string(const std::string& text, const std::string& display_name,
                                  const ComponentRegistry& registry);
/// From a document already parsed (parse_yaml in yaml_reader.hpp) and perhaps
/// edited, as `multibody-sim sweep` does per run; `source` names the file in
/// messages and is where relative includes are resolved from.
Model load_yaml_model(const YamlField& root, const std::string& source);

}  // namespace hamilton
