# Warnings and sanitizers applied to every libhamilton target.
add_library(hamilton_build_flags INTERFACE)
target_compile_options(hamilton_build_flags INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
  -Wcast-align -Woverloaded-virtual -Wconversion -Wno-sign-conversion)
if(HAMILTON_WERROR)
  target_compile_options(hamilton_build_flags INTERFACE -Werror)
endif()
if(HAMILTON_SANITIZE)
  # GCC's -Wmaybe-uninitialized gives false positives under the sanitizers'
  # instrumentation (seen in std::regex at -O1); the Release build keeps it.
  target_compile_options(hamilton_build_flags INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
    $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  target_link_options(hamilton_build_flags INTERFACE -fsanitize=address,undefined)
endif()
if(HAMILTON_BUILD_FUZZERS)
  # AddressSanitizer in every libhamilton target; libFuzzer's coverage
  # counters only in the loaders (libhamilton/model/CMakeLists.txt), whose
  # branches the fuzzers explore: in the numerical code they would slow the
  # sanitized suite, built in the same directory by CI, about fivefold. Only
  # the fuzz targets link libFuzzer's main (fuzz/CMakeLists.txt).
  target_compile_options(hamilton_build_flags INTERFACE -fsanitize=address -fno-omit-frame-pointer)
  target_link_options(hamilton_build_flags INTERFACE -fsanitize=address)
endif()
