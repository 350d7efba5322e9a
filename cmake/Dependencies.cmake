# Every dependency comes from Debian's packages; scripts/setup.sh installs them.
# A missing one stops configuration with the package to install.

macro(hamilton_require package debian_package)
  find_package(${package} ${ARGN} QUIET)
  if(NOT ${package}_FOUND)
    message(FATAL_ERROR
      "libhamilton needs ${package}: install the Debian package '${debian_package}' "
      "(sudo apt-get install ${debian_package}, or run scripts/setup.sh)")
  endif()
endmacro()

hamilton_require(Eigen3 libeigen3-dev 3.3)
hamilton_require(yaml-cpp libyaml-cpp-dev)
hamilton_require(spdlog libspdlog-dev)
hamilton_require(SUNDIALS libsundials-dev COMPONENTS cvode ida nvecserial sunmatrixdense sunlinsoldense
  sunnonlinsolfixedpoint
  sunmatrixsparse sunlinsolklu)
hamilton_require(CLI11 libcli11-dev)

include(${CMAKE_CURRENT_LIST_DIR}/SuiteSparseKLU.cmake)
if(NOT TARGET SuiteSparse::KLU)
  message(FATAL_ERROR "libhamilton needs SuiteSparse KLU: install the Debian package "
    "'libsuitesparse-dev' (sudo apt-get install libsuitesparse-dev, or run scripts/setup.sh)")
endif()
hamilton_require(nlohmann_json nlohmann-json3-dev)
hamilton_require(urdfdom liburdfdom-dev)
if(HAMILTON_BUILD_TESTS)
  hamilton_require(GTest libgtest-dev)
endif()
if(HAMILTON_BUILD_BENCHMARKS)
  hamilton_require(benchmark libbenchmark-dev)
endif()
