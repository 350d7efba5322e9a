# Model files: the native YAML loader, the component registry that maps
# each `type:` to its builder, and the format dispatch of load_model().
add_library(hamilton_model
  chain_model.cpp
  component_registry.cpp
  effect_components.cpp
  load_model.cpp
  magnitude_limits.cpp
  mesh_path.cpp
  rigid_components.cpp
  urdf_loader.cpp
  urdf_visuals.cpp
  utf8.cpp
  yaml_include.cpp
  yaml_joint_targets.cpp
  yaml_loader.cpp
  yaml_reader.cpp
  yaml_visual.cpp
)
target_include_directories(hamilton_model PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>)
target_link_libraries(hamilton_model
  PUBLIC hamilton_core hamilton_bodies hamilton_joints hamilton_effects
  PRIVATE yaml-cpp hamilton_build_flags)
set_target_properties(hamilton_model PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(HAMILTON_BUILD_FUZZERS)
  # libFuzzer's coverage feedback comes from the loaders (cmake/Warnings.cmake).
  target_compile_options(hamilton_model PRIVATE -fsanitize=fuzzer-no-link)
endif()
# URDF import: urdfdom and its console_bridge and TinyXML, private to the loader.
target_include_directories(hamilton_model SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(hamilton_model PRIVATE ${urdfdom_LIBRARIES} tinyxml)
