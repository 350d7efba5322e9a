#pragma once
// multibody-sim types [NAME]: the component types a model file can name,
// from the component registry (each type's own descriptor).

#include <string>

namespace msim {

// Without a name: every body, joint, effect and surface type, one per line,
// the type name first, then its kind and a one-line description. With a
// name: its fields with units and defaults. An unknown name is bad input.
int types_command(const std::string& name);

}  // namespace msim
