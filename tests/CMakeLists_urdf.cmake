# URDF import: the three robot files in models/urdf load, merged inertia,
# joint-space initial state, the double pendulum against its code-built
# twin, the arms under gravity, and every kind of bad file. The 10 s arm
# runs (UrdfLong.*) carry the CTest label `long`: `ctest -LE long` skips them.
include(GoogleTest)
add_executable(test_urdf ${CMAKE_CURRENT_LIST_DIR}/test_urdf.cpp)
target_link_libraries(test_urdf
  PRIVATE hamilton_model hamilton_schemes GTest::gtest_main GTest::gmock hamilton_test_support
  hamilton_build_flags)
target_compile_definitions(test_urdf PRIVATE URDF_DIR="${PROJECT_SOURCE_DIR}/models/urdf")
gtest_discover_tests(test_urdf TEST_FILTER "-UrdfLong.*" DISCOVERY_TIMEOUT 60)
gtest_discover_tests(test_urdf TEST_FILTER "UrdfLong.*" DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS long TIMEOUT 600)
