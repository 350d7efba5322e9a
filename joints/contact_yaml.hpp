#pragma once
// The field every contact type shares in a model file: Newton's restitution.
//
// Includes yaml-cpp (through model/component_registry.hpp): not installed.

#include "model/component_registry.hpp"
#include "model/field_readers.hpp"

namespace hamilton {

/// The `restitution` field's row of a contact type's field table.
inline FieldSpec restitution_field() {
  return {"restitution", "", "0",
          "Newton's coefficient e in [0, 1]: the normal velocity after an impact is -e times that "
          "before (1: elastic, energy kept exactly; 0: plastic)"};
}

/// The `restitution` field of a contact (0 when absent), checked to be in [0, 1].
inline double read_restitution(YamlMap& node) {
  double e = 0.0;
  if (auto f = node.optional("restitution")) {
    e = f->number();
    if (!(e >= 0.0 && e <= 1.0)) f->fail("restitution must be in [0, 1]");
  }
  return e;
}

}  // namespace hamilton
