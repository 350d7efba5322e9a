#pragma once
// Equilibration scales that are powers of two: scaling by one is exact, so an
// equilibrated matrix and its solutions carry no extra round-off.

#include <bit>
#include <cmath>
#include <cstdint>

namespace hamilton {

/// The power of two nearest 1 / x, 2^-e for x = m 2^e with m in [0.5, 1)
/// (frexp's e); 1 for x = 0 or not finite. Read off the exponent bits:
/// frexp and ldexp were 3% of a double-pendulum step.
inline double inverse_power_of_two(double x) {
  if (!(x > 0.0) || !std::isfinite(x)) return 1.0;
  const auto bits = std::bit_cast<std::uint64_t>(x);
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  const int result = 2045 - biased;  // biased exponent of 2^-(biased - 1022)
  if (biased == 0 || result < 1 || result > 2046) {
    int e = 0;  // subnormal or out of range: the slow, exact way
    std::frexp(x, &e);
    return std::ldexp(1.0, -e);
  }
  return std::bit_cast<double>(static_cast<std::uint64_t>(result) << 52);
}

}  // namespace hamilton
