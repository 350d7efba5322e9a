# A separate project built against the INSTALLED libhamilton package
# (scripts/ci/consumer.sh): it finds the package and builds the examples of
# apps/examples/ exactly as a user's project would.
cmake_minimum_required(VERSION 3.20)
project(libhamilton_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(libhamilton 0.1 REQUIRED)
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../../apps/examples examples)
