# Effects: potentials (gravity, springs) and forces (dampers, loads). A model
# gets an effect only when it declares it.
add_library(hamilton_effects
  applied_force.cpp
  applied_torque.cpp
  damper.cpp
  effect_yaml.cpp
  gravity.cpp
  joint_damper.cpp
  joint_spring.cpp
  joint_targets.cpp
  point_pair.cpp
  prescribed_motion.cpp
  spring.cpp
  time_function.cpp
  viscous_drag.cpp
)
target_include_directories(hamilton_effects PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>)
target_link_libraries(hamilton_effects PUBLIC hamilton_core hamilton_joints
  PRIVATE hamilton_registry hamilton_build_flags)
