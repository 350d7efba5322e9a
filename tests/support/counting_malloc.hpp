#pragma once
// Replaces malloc, calloc and realloc in the test binary that includes this
// header (include it from exactly one source file of the binary) with
// counting wrappers around glibc's, so that a test can show that a step
// allocates nothing: operator new and Eigen both allocate through malloc.
// Sanitizer builds intercept malloc themselves: there counting is off
// (kCountingMalloc false) and allocation tests skip.

#include <atomic>
#include <cstddef>

#include "support/sanitizers.hpp"

#if HAMILTON_TEST_UNDER_ASAN
inline constexpr bool kCountingMalloc = false;
#else
inline constexpr bool kCountingMalloc = true;
#endif

inline std::atomic<long> g_allocations{0};

#if !HAMILTON_TEST_UNDER_ASAN
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* malloc(std::size_t size) {
  ++g_allocations;
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  ++g_allocations;
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  ++g_allocations;
  return __libc_realloc(p, size);
}
}
#endif
