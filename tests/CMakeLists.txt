include(GoogleTest)

# One executable per area; every test links the whole library.
function(hamilton_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hamilton_model hamilton_schemes GTest::gmock
    GTest::gtest_main hamilton_build_flags)
  target_compile_definitions(${name} PRIVATE HAMILTON_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

hamilton_test(test_jacobians test_jacobians.cpp)
hamilton_test(test_bowl_paper test_bowl_paper.cpp)
include(CMakeLists_sundials.cmake)
include(CMakeLists_loader.cmake)
hamilton_test(test_no_allocation test_no_allocation.cpp)
hamilton_test(test_effects test_effects.cpp)
hamilton_test(test_rigid_joints test_rigid_joints.cpp)
hamilton_test(test_redundancy test_redundancy.cpp)
hamilton_test(test_chain_model test_chain_model.cpp)
add_executable(test_cli test_cli.cpp)
target_link_libraries(test_cli PRIVATE nlohmann_json::nlohmann_json GTest::gmock GTest::gtest_main
  hamilton_build_flags)
target_compile_definitions(test_cli PRIVATE MULTIBODY_SIM="$<TARGET_FILE:multibody-sim>"
  MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
add_dependencies(test_cli multibody-sim)
gtest_discover_tests(test_cli DISCOVERY_TIMEOUT 60)
include(CMakeLists_urdf.cmake)
