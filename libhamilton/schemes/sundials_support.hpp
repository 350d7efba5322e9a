#pragma once
// What the two SUNDIALS baselines share (internal to libhamilton/schemes).

#include <cstdio>
#include <string>

namespace hamilton {

// "%g" without the leading zero of the exponent: 1e-8, not 1e-08.
inline std::string format_number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", x);
  std::string s = buffer;
  for (const char* zero_exponent : {"e-0", "e+0"}) {
    const auto at = s.find(zero_exponent);
    if (at != std::string::npos) s.erase(at + 2, 1);
  }
  return s;
}

}  // namespace hamilton
