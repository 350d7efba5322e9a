#pragma once
// The message of the ModelFileError that loading a model text must throw,
// for the bad-input tests to compare with the file:line:column: field:
// reason they expect. A text that loads is a test failure (and gives "").

#include <gtest/gtest.h>

#include <string>

#include "hamilton/errors.hpp"
#include "model/yaml_loader.hpp"

namespace hamilton::testing {

// `text` loaded as the file "bad.yaml", with the built-in component types.
inline std::string error_of(const std::string& text) {
  try {
    load_yaml_model_from_string(text, "bad.yaml");
  } catch (const ModelFileError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ModelFileError for:\n" << text;
  return "";
}

// The same with the component types of `registry`.
inline std::string error_of(const std::string& text, const ComponentRegistry& registry) {
  try {
    load_yaml_model_from_string(text, "bad.yaml", registry);
  } catch (const ModelFileError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ModelFileError for:\n" << text;
  return "";
}

}  // namespace hamilton::testing
