cmake_minimum_required(VERSION 3.20)
project(libhamilton VERSION 0.1.0 LANGUAGES C CXX)

# libhamilton: multibody dynamics by direct solution of Hamilton's law,
# constraints appended by Lagrange multipliers and enforced at step ends.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HAMILTON_WERROR "Treat compiler warnings as errors" OFF)
option(HAMILTON_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HAMILTON_BUILD_TESTS "Build the GoogleTest suite" ON)
option(HAMILTON_BUILD_BENCHMARKS "Build the Google Benchmark targets" OFF)
option(HAMILTON_BENCH_MUJOCO
  "Build benchmarks/mujoco_peer against MuJoCo (libmujoco-dev; with HAMILTON_BUILD_BENCHMARKS)" OFF)
option(HAMILTON_BUILD_FUZZERS "Build the libFuzzer targets of the model loaders (clang only)" OFF)
# Eigen's and the standard headers parsed once per large library target
# (the core, the joints, the command's library) instead of once per file:
# measured on a clean Release build, 24-31% less compile CPU for their
# files (files without it: 10% less, the load's drift), about 40 s of a
# clean Release build on 2 cores. The test executables reuse one of their
# own that adds GoogleTest and the most included project headers
# (tests/CMakeLists.txt): 321 -> 264 s of compile CPU for their files, the
# header's own 12 s included (a clean Release build, -j1, same load). With
# ccache, set its sloppiness to pch_defines,time_macros so these files stay cached.
option(HAMILTON_PRECOMPILED_HEADERS "Precompile the common external headers" ON)
set(HAMILTON_PCH_HEADERS <Eigen/Core> <Eigen/Geometry> <Eigen/LU> <Eigen/Cholesky>
  <cmath> <string> <vector> <memory> <optional> <map> <functional> <sstream> <algorithm>)
set(HAMILTON_PYTHON AUTO CACHE STRING
  "The Python package (python/): AUTO when Python3_EXECUTABLE has NumPy and pybind11, ON, OFF")
if(HAMILTON_BUILD_FUZZERS AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "HAMILTON_BUILD_FUZZERS needs clang (libFuzzer): configure with "
                      "-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
endif()

include(cmake/Dependencies.cmake)
include(cmake/Warnings.cmake)

add_subdirectory(libhamilton)
add_subdirectory(bodies)
add_subdirectory(joints)
add_subdirectory(effects)
add_subdirectory(libhamilton/schemes)
add_subdirectory(libhamilton/model)
add_subdirectory(libhamilton/api)
add_subdirectory(apps)
include(cmake/Install.cmake)

if(HAMILTON_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HAMILTON_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
elseif(HAMILTON_BENCH_MUJOCO)
  message(FATAL_ERROR "HAMILTON_BENCH_MUJOCO needs HAMILTON_BUILD_BENCHMARKS=ON")
endif()
if(HAMILTON_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
if(NOT HAMILTON_PYTHON STREQUAL "OFF")
  add_subdirectory(python)
endif()
