#!/usr/bin/env bash
# The thread test (tests/test_api_threads.cpp: four simulations in parallel
# threads against sequential runs, bit for bit) under ThreadSanitizer, in
# its own build directory; only that test and the libraries it needs are
# built, with line tables only (-g1: reports keep file:line, compiling is
# about 40% faster than with -g).
set -euo pipefail
cd "$(dirname "$0")/../.."
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" \
  -DCMAKE_CXX_FLAGS="-fsanitize=thread -fno-omit-frame-pointer" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" -DHAMILTON_WERROR=ON "${launcher[@]}" >/dev/null
cmake --build build-tsan -j"$(nproc)" --target test_api_threads
TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" build-tsan/tests/test_api_threads
echo "ThreadSanitizer: thread test passed"
