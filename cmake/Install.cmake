# `cmake --install`: the public headers under include/libhamilton (so that
# installed code includes them exactly as the tree does: "hamilton/...",
# "bodies/...", "joints/...", "effects/...", "model/...", "schemes/..."),
# the libraries, multibody-sim, and the CMake package libhamiltonConfig.cmake
# with its version file; consumers link libhamilton::hamilton_api
# (docs/api.md, tests/consumer/).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(HAMILTON_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/libhamilton)
set(HAMILTON_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/libhamilton)
set(hamilton_installed_targets hamilton_core hamilton_registry hamilton_bodies hamilton_joints hamilton_effects
  hamilton_schemes hamilton_model hamilton_api)

foreach(t IN LISTS hamilton_installed_targets)
  target_include_directories(${t} INTERFACE $<INSTALL_INTERFACE:${HAMILTON_INSTALL_INCLUDEDIR}>)
endforeach()
install(TARGETS ${hamilton_installed_targets} hamilton_build_flags EXPORT libhamiltonTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS multibody-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Public headers. Internal ones stay out: they include third-party headers
# that are private dependencies (yaml-cpp, SUNDIALS, KLU) or are loader
# internals: model/yaml_reader.hpp, model/component_registry.hpp,
# model/component_type.hpp, model/field_readers.hpp, the components' *_yaml.hpp
# readers, schemes/sundials_support.hpp, src/*.hpp.
install(DIRECTORY libhamilton/include/hamilton DESTINATION ${HAMILTON_INSTALL_INCLUDEDIR})
foreach(dir bodies joints effects)
  install(DIRECTORY ${dir} DESTINATION ${HAMILTON_INSTALL_INCLUDEDIR}
    FILES_MATCHING PATTERN "*.hpp" PATTERN "*_yaml.hpp" EXCLUDE)
endforeach()
install(FILES libhamilton/model/model.hpp libhamilton/model/geometry.hpp libhamilton/model/load_model.hpp
  libhamilton/model/yaml_loader.hpp libhamilton/model/urdf_loader.hpp
  DESTINATION ${HAMILTON_INSTALL_INCLUDEDIR}/model)
install(FILES libhamilton/schemes/scheme_factory.hpp libhamilton/schemes/implicit_scheme.hpp
  libhamilton/schemes/cvode_scheme.hpp libhamilton/schemes/ida_scheme.hpp
  DESTINATION ${HAMILTON_INSTALL_INCLUDEDIR}/schemes)

install(EXPORT libhamiltonTargets NAMESPACE libhamilton:: DESTINATION ${HAMILTON_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/libhamiltonConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/libhamiltonConfig.cmake INSTALL_DESTINATION ${HAMILTON_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/libhamiltonConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/libhamiltonConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/libhamiltonConfigVersion.cmake cmake/SuiteSparseKLU.cmake
  DESTINATION ${HAMILTON_INSTALL_CMAKEDIR})

# `cmake --build build --target docs`: the Doxygen API reference of the
# public headers (Doxyfile) in build/docs/html.
find_program(HAMILTON_DOXYGEN doxygen)
if(HAMILTON_DOXYGEN)
  add_custom_target(docs
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/docs
    COMMAND ${CMAKE_COMMAND} -E env
      sh -c "( cat Doxyfile; echo OUTPUT_DIRECTORY=${CMAKE_CURRENT_BINARY_DIR}/docs ) | ${HAMILTON_DOXYGEN} -"
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    COMMENT "Doxygen API reference in ${CMAKE_CURRENT_BINARY_DIR}/docs/html"
    VERBATIM)
else()
  add_custom_target(docs
    COMMAND ${CMAKE_COMMAND} -E echo "docs: install the Debian package 'doxygen' (scripts/setup.sh)"
    COMMAND ${CMAKE_COMMAND} -E false)
endif()
