#pragma once
// Whether a scheme refuses to start from a model's initial state, and why
// (tests of starts that violate a stop or a limit).

#include <optional>
#include <string>

#include "hamilton/errors.hpp"
#include "model/model.hpp"
#include "schemes/scheme_factory.hpp"

namespace hamilton::testing {

// The ModelError's message when the scheme `name` refuses the model's
// initial state; nothing when it starts.
inline std::optional<std::string> start_refusal(const Model& model, const char* name) {
  SchemeSpec spec;
  spec.name = name;
  auto scheme = make_scheme(model.system, spec);
  try {
    scheme->initialize(model.initial.state);
  } catch (const ModelError& e) {
    return std::string(e.what());
  }
  return std::nullopt;
}

}  // namespace hamilton::testing
