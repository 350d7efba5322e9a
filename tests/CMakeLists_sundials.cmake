# The SUNDIALS baselines (CVODE, IDA) on the paper's bowl; included from
# tests/CMakeLists.txt.
include(GoogleTest)
add_executable(test_sundials ${CMAKE_CURRENT_LIST_DIR}/test_sundials.cpp)
target_link_libraries(test_sundials PRIVATE hamilton_schemes GTest::gtest_main hamilton_build_flags)
gtest_discover_tests(test_sundials DISCOVERY_TIMEOUT 60)
