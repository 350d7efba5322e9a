#pragma once
// HAMILTON_TEST_UNDER_ASAN is 1 in an AddressSanitizer build, whichever
// compiler: GCC defines __SANITIZE_ADDRESS__, clang answers
// __has_feature(address_sanitizer). The sanitizers intercept malloc and make
// runs about 80 times slower, so tests shorten or skip on it.

#if defined(__SANITIZE_ADDRESS__)
#define HAMILTON_TEST_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define HAMILTON_TEST_UNDER_ASAN 1
#endif
#endif
#ifndef HAMILTON_TEST_UNDER_ASAN
#define HAMILTON_TEST_UNDER_ASAN 0
#endif
