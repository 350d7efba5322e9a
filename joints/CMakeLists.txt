# Equation libraries per joint type. Each joint is one header/source pair
# implementing hamilton::Constraint (libhamilton/include/hamilton/constraint.hpp),
# written on the bodies' point maps so that it never looks inside a body.
add_library(hamilton_joints
  point_on_surface.cpp
  surface.cpp
)
target_include_directories(hamilton_joints PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>)
target_link_libraries(hamilton_joints PUBLIC hamilton_core hamilton_bodies PRIVATE hamilton_build_flags)
