# Equation libraries per joint type. Each joint is one header/source pair
# implementing hamilton::Constraint (libhamilton/include/hamilton/constraint.hpp),
# written on the bodies' point maps so that it never looks inside a body, with
# its model-file descriptor (HAMILTON_COMPONENT_TYPE); frame_yaml reads frames.
add_library(hamilton_joints
  point_on_surface.cpp
  surface.cpp
  polynomial_surface.cpp
  frame.cpp
  bilinear_constraint.cpp
  frame_joint.cpp
  spherical_joint.cpp
  revolute_joint.cpp
  in_plane_revolute_joint.cpp
  universal_joint.cpp
  prismatic_joint.cpp
  cylindrical_joint.cpp
  planar_joint.cpp
  scalar_joint_coordinate.cpp
  joint_coupler.cpp
  fixed_joint.cpp
  distance_joint.cpp
  sphere_contact.cpp
  screw_joint.cpp
  frame_yaml.cpp
  plane_contact.cpp
  surface_contact.cpp
  offset_surface.cpp
  joint_limit.cpp
)
target_include_directories(hamilton_joints PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>)
target_link_libraries(hamilton_joints PUBLIC hamilton_core hamilton_bodies
  PRIVATE hamilton_registry hamilton_build_flags)
if(HAMILTON_PRECOMPILED_HEADERS)
  target_precompile_headers(hamilton_joints PRIVATE ${HAMILTON_PCH_HEADERS})
endif()
