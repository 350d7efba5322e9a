#pragma once
// Cache hints for the step's per-component loops.
//
// The step visits the bodies and constraints in turn, each with a few small
// heap arrays (its matrix slots, a joint's row entries). On a long chain
// those no longer fit in cache, and each array is too short for the hardware
// prefetcher to catch on: its first lines arrived at full memory latency.
// Hinting the next component's arrays while the current one is evaluated
// hides that (docs/performance.md, the chain against N). Only a hint: no
// effect on any value.

#include <cstddef>
#include <vector>

namespace hamilton {

/// Asks for the cache lines of [p, p + bytes) to be loaded.
inline void prefetch(const void* p, std::size_t bytes) {
  const char* first = static_cast<const char*>(p);
  for (std::size_t offset = 0; offset < bytes; offset += 64) __builtin_prefetch(first + offset);
}

/// The same for a vector's elements.
template <class T>
void prefetch(const std::vector<T>& v) {
  prefetch(v.data(), v.size() * sizeof(T));
}

}  // namespace hamilton
