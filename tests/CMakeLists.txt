include(GoogleTest)

# What several tests need: a scratch directory, a command line run
# (tests/support/).
add_library(hamilton_test_support STATIC support/temp_directory.cpp support/run_command.cpp)
target_include_directories(hamilton_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hamilton_test_support PRIVATE hamilton_build_flags)

# What every area's test executable compiles with (hamilton_test below).
function(hamilton_test_settings name)
  target_link_libraries(${name} PRIVATE hamilton_model hamilton_schemes GTest::gmock
    GTest::gtest_main hamilton_test_support hamilton_build_flags)
  target_compile_definitions(${name} PRIVATE HAMILTON_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
endfunction()

# GoogleTest's, Eigen's and the most included project headers parsed once for
# all test executables: a target that only holds the precompiled header, with
# the same settings, so that every test can reuse it.
if(HAMILTON_PRECOMPILED_HEADERS)
  add_library(hamilton_test_pch STATIC support/temp_directory.cpp)
  hamilton_test_settings(hamilton_test_pch)
  target_precompile_headers(hamilton_test_pch PRIVATE ${HAMILTON_PCH_HEADERS}
    <gtest/gtest.h> <gmock/gmock.h> <fstream> <random> <filesystem>
    <model/yaml_loader.hpp> <model/load_model.hpp> <hamilton/hamilton_scheme.hpp>
    <hamilton/simulator.hpp> <hamilton/errors.hpp>)
endif()

# One executable per area; every test links the whole library.
function(hamilton_test name)
  add_executable(${name} ${ARGN})
  hamilton_test_settings(${name})
  if(HAMILTON_PRECOMPILED_HEADERS)
    target_precompile_headers(${name} REUSE_FROM hamilton_test_pch)
  endif()
  # Suites named *Long carry the label `long` (too slow under the sanitizers).
  gtest_discover_tests(${name} TEST_FILTER "-*Long.*" DISCOVERY_TIMEOUT 60)
  gtest_discover_tests(${name} TEST_FILTER "*Long.*" DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS long TIMEOUT 600)
endfunction()

hamilton_test(test_jacobians test_jacobians.cpp)
hamilton_test(test_bowl_paper test_bowl_paper.cpp)
include(CMakeLists_sundials.cmake)
include(CMakeLists_loader.cmake)
hamilton_test(test_no_allocation test_no_allocation.cpp)
hamilton_test(test_effects test_effects.cpp)
hamilton_test(test_rigid_joints test_rigid_joints.cpp)
# The conformance suite registers one test per registered component type at
# run time; ctest lists them as Conformance/<type>, from the same collected
# list the registry is built from (libhamilton/model/CMakeLists.txt).
add_executable(test_conformance test_conformance.cpp)
target_link_libraries(test_conformance PRIVATE hamilton_model GTest::gtest hamilton_build_flags)
target_include_directories(test_conformance PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(test_conformance PRIVATE HAMILTON_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
foreach(type IN LISTS HAMILTON_COMPONENT_TYPES)
  add_test(NAME Conformance/${type}
    COMMAND test_conformance --gtest_filter=Conformance.${type})
endforeach()
gtest_discover_tests(test_conformance TEST_FILTER "ConformanceSuite.*" DISCOVERY_TIMEOUT 60)
hamilton_test(test_redundancy test_redundancy.cpp)
hamilton_test(test_chain_model test_chain_model.cpp)
hamilton_test(test_increment_history test_increment_history.cpp)
hamilton_test(test_composition test_composition.cpp)
target_link_libraries(test_composition PRIVATE hamilton_api)
hamilton_test(test_sparse_baselines test_sparse_baselines.cpp)
add_executable(test_cli test_cli.cpp)
target_link_libraries(test_cli PRIVATE nlohmann_json::nlohmann_json GTest::gmock GTest::gtest_main
  hamilton_test_support hamilton_build_flags)
target_compile_definitions(test_cli PRIVATE MULTIBODY_SIM="$<TARGET_FILE:multibody-sim>"
  MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
add_dependencies(test_cli multibody-sim)
gtest_discover_tests(test_cli DISCOVERY_TIMEOUT 60)
include(CMakeLists_urdf.cmake)
include(CMakeLists_study.cmake)
include(CMakeLists_sweep.cmake)
hamilton_test(test_api_reactions test_api_reactions.cpp)
target_link_libraries(test_api_reactions PRIVATE hamilton_api)
hamilton_test(test_api_threads test_api_threads.cpp)
target_link_libraries(test_api_threads PRIVATE hamilton_api)
hamilton_test(test_api_simulation test_api_simulation.cpp)
target_link_libraries(test_api_simulation PRIVATE hamilton_api)
hamilton_test(test_api_logging test_api_logging.cpp)
target_link_libraries(test_api_logging PRIVATE hamilton_api)
add_subdirectory(hard_cases)
hamilton_test(test_joint_elements test_joint_elements.cpp)
hamilton_test(test_model_files test_model_files.cpp)
hamilton_test(test_joint_targets test_joint_targets.cpp)
target_link_libraries(test_joint_targets PRIVATE hamilton_api)
hamilton_test(test_yaml_joint_targets test_yaml_joint_targets.cpp)
target_link_libraries(test_yaml_joint_targets PRIVATE hamilton_api)
hamilton_test(test_api_joint_state test_api_joint_state.cpp)
target_link_libraries(test_api_joint_state PRIVATE hamilton_api)
hamilton_test(test_coupler_wrap test_coupler_wrap.cpp)
target_link_libraries(test_coupler_wrap PRIVATE hamilton_api)
hamilton_test(test_block_factorization test_block_factorization.cpp)
target_include_directories(test_block_factorization PRIVATE ${PROJECT_SOURCE_DIR}/libhamilton/src)
hamilton_test(test_small_dense_lu test_small_dense_lu.cpp)
target_include_directories(test_small_dense_lu PRIVATE ${PROJECT_SOURCE_DIR}/libhamilton/src)
hamilton_test(test_step_assembler test_step_assembler.cpp)
target_include_directories(test_step_assembler PRIVATE ${PROJECT_SOURCE_DIR}/libhamilton/src)
hamilton_test(test_particle_on_surface test_particle_on_surface.cpp)
hamilton_test(test_joint_gallery test_joint_gallery.cpp)
target_link_libraries(test_joint_gallery PRIVATE hamilton_api)
add_subdirectory(browser)
hamilton_test(test_geometry test_geometry.cpp)
target_link_libraries(test_geometry PRIVATE hamilton_api hamilton_viewer)
hamilton_test(test_screw_joint test_screw_joint.cpp)
hamilton_test(test_robustness test_robustness.cpp)
# The layer graph from the includes: no include points up a layer
# (scripts/check_layers.py, docs/architecture.md).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME Layers COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_layers.py)
  # Every file README.md and docs/ name exists (scripts/check_doc_paths.py).
  add_test(NAME DocPaths COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_doc_paths.py)
endif()
hamilton_test(test_reduced_scheme test_reduced_scheme.cpp)
target_link_libraries(test_reduced_scheme PRIVATE hamilton_api)
hamilton_test(test_newton_linear test_newton_linear.cpp)
hamilton_test(test_tree_recursion test_tree_recursion.cpp)
target_include_directories(test_tree_recursion PRIVATE ${PROJECT_SOURCE_DIR}/libhamilton/src)
hamilton_test(test_contacts test_contacts.cpp)
target_link_libraries(test_contacts PRIVATE hamilton_api)
hamilton_test(test_energy_account test_energy_account.cpp)
hamilton_test(test_friction test_friction.cpp)
hamilton_test(test_box_contacts test_box_contacts.cpp)
hamilton_test(test_non_negative_least_squares test_non_negative_least_squares.cpp)
hamilton_test(test_rolling test_rolling.cpp)
hamilton_test(test_surface_contact test_surface_contact.cpp)
