#include "magnitude_limits.hpp"

#include <cmath>
#include <sstream>

namespace hamilton {

std::optional<std::string> magnitude_problem(double x, bool positive) {
  std::ostringstream s;
  if (std::abs(x) > kLargestMagnitude)
    s << x << " is beyond the magnitudes a model can hold (at most " << kLargestMagnitude
      << " in SI units)";
  else if (positive && x > 0.0 && x < kSmallestPositive)
    s << x << " is below the smallest positive magnitude a model can hold (" << kSmallestPositive
      << " in SI units)";
  else
    return std::nullopt;
  return s.str();
}

}  // namespace hamilton
