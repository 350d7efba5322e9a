# `multibody-sim study --quick` on the bowl: its CSV and plots, and their
# numbers against known orders and conservation (test_study.cpp).
add_executable(test_study ${CMAKE_CURRENT_LIST_DIR}/test_study.cpp)
target_link_libraries(test_study PRIVATE GTest::gtest_main hamilton_build_flags)
target_compile_definitions(test_study PRIVATE MULTIBODY_SIM="$<TARGET_FILE:multibody-sim>"
  MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
add_dependencies(test_study multibody-sim)
gtest_discover_tests(test_study DISCOVERY_TIMEOUT 60)
