# The component registry and its YAML reader: what every component type's
# descriptor (bodies/, joints/, effects/) is written against. Below the
# component libraries, above the core.
add_library(hamilton_registry
  component_registry.cpp
  field_readers.cpp
  magnitude_limits.cpp
  yaml_reader.cpp
)
target_include_directories(hamilton_registry PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>)
target_link_libraries(hamilton_registry
  PUBLIC hamilton_core yaml-cpp
  PRIVATE hamilton_build_flags)
set_target_properties(hamilton_registry PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Every component type: the HAMILTON_COMPONENT_TYPE(kind, type) lines of the
# component libraries' sources, collected into one generated registration
# list. It is compiled into hamilton_model and names each descriptor, so the
# linker keeps them from the static libraries (a static registrar object
# would be dropped). Editing a component source re-runs this scan.
set(HAMILTON_COMPONENT_TYPES "")
set(hamilton_declarations "")
set(hamilton_registrations "")
foreach(kind body joint effect surface)
  foreach(lib hamilton_bodies hamilton_joints hamilton_effects)
    get_target_property(lib_dir ${lib} SOURCE_DIR)
    get_target_property(lib_sources ${lib} SOURCES)
    foreach(src IN LISTS lib_sources)
      set(path ${lib_dir}/${src})
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${path})
      file(STRINGS ${path} lines REGEX "^HAMILTON_COMPONENT_TYPE\\(${kind}, [a-z_0-9]+\\)")
      foreach(line IN LISTS lines)
        string(REGEX REPLACE "^HAMILTON_COMPONENT_TYPE\\(${kind}, ([a-z_0-9]+)\\).*" "\\1" type "${line}")
        list(APPEND HAMILTON_COMPONENT_TYPES ${type})
        string(APPEND hamilton_declarations "HAMILTON_COMPONENT_TYPE(${kind}, ${type});\n")
        string(APPEND hamilton_registrations
          "  r.add(ComponentKind::${kind}, \"${type}\", hamilton_describe_${kind}_${type}());\n")
      endforeach()
    endforeach()
  endforeach()
endforeach()
foreach(kind Body Joint Effect Surface)
  string(TOLOWER ${kind} lower)
  string(REPLACE "ComponentKind::${lower}," "ComponentKind::${kind}," hamilton_registrations
    "${hamilton_registrations}")
endforeach()
set(HAMILTON_COMPONENT_TYPES ${HAMILTON_COMPONENT_TYPES} PARENT_SCOPE)
configure_file(builtin_component_types.cpp.in
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_component_types.cpp @ONLY)

# Model files: the native YAML loader, the URDF loader and the format
# dispatch of load_model(), all on the registry's types.
add_library(hamilton_model
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_component_types.cpp
  chain_model.cpp
  load_model.cpp
  mesh_path.cpp
  urdf_loader.cpp
  urdf_visuals.cpp
  utf8.cpp
  yaml_include.cpp
  yaml_joint_targets.cpp
  yaml_loader.cpp
  yaml_visual.cpp
)
target_include_directories(hamilton_model PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>)
target_link_libraries(hamilton_model
  PUBLIC hamilton_core hamilton_bodies hamilton_joints hamilton_effects
  PUBLIC hamilton_registry
  PRIVATE yaml-cpp hamilton_build_flags)
set_target_properties(hamilton_model PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(HAMILTON_BUILD_FUZZERS)
  # libFuzzer's coverage feedback comes from the loaders (cmake/Warnings.cmake).
  target_compile_options(hamilton_model PRIVATE -fsanitize=fuzzer-no-link)
  target_compile_options(hamilton_registry PRIVATE -fsanitize=fuzzer-no-link)
endif()
# URDF import: urdfdom and its console_bridge and TinyXML, private to the loader.
target_include_directories(hamilton_model SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(hamilton_model PRIVATE ${urdfdom_LIBRARIES} tinyxml)
