#pragma once
// The range of magnitudes a model file may hold, in SI units: every number
// at most 1e15 in size, every positive quantity (a mass, a length, a
// tolerance, a step) at least 1e-15. Beyond it the terms of the step
// equations would differ from unit-sized ones by more than a double's
// precision (or overflow: mass 1e308 times gravity), so the model could not
// be solved, and the value is nearly always a slip of units or exponent.
// The YAML reader and the URDF importer refuse such values at their field
// before anything is built (docs/model-format.md).

#include <optional>
#include <string>

namespace hamilton {

inline constexpr double kLargestMagnitude = 1e15;
inline constexpr double kSmallestPositive = 1e-15;

/// Why `x` (finite) is outside the range, or nothing; `positive` for a
/// quantity that must be > 0.
std::optional<std::string> magnitude_problem(double x, bool positive);

}  // namespace hamilton
