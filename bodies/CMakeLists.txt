# Equation libraries per body type. Each body is one header/source pair
# implementing hamilton::Body (libhamilton/include/hamilton/body.hpp).
add_library(hamilton_bodies
  particle.cpp
  rigid_body.cpp
  surface_particle.cpp
)
target_include_directories(hamilton_bodies PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>)
target_link_libraries(hamilton_bodies PUBLIC hamilton_core PRIVATE hamilton_build_flags)
