# Equation libraries per body type. Each body is one header/source pair
# implementing hamilton::Body (libhamilton/include/hamilton/body.hpp), with its
# model-file descriptor (HAMILTON_COMPONENT_TYPE, libhamilton/model/component_type.hpp).
add_library(hamilton_bodies
  particle.cpp
  rigid_body.cpp
  surface_particle.cpp
)
target_include_directories(hamilton_bodies PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>)
# Each body type's model-file descriptor is written against the registry.
target_link_libraries(hamilton_bodies PUBLIC hamilton_core
  PRIVATE hamilton_registry hamilton_build_flags)
