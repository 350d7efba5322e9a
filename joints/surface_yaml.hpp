#pragma once
// The descriptor every surface type shares: its conformance fixture is a
// particle held on it by point_on_surface, started near `near`.
//
// Includes yaml-cpp (through model/component_registry.hpp): not installed.

#include <string>
#include <vector>

#include "model/component_registry.hpp"

namespace hamilton {

ComponentType surface_type(std::string summary, std::vector<FieldSpec> fields, SurfaceBuilder build,
                           bool quadratic, const std::string& surface, const Vector3& near);

}  // namespace hamilton
