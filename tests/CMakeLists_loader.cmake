# The YAML model loader: the reference models load, and every kind of bad
# input gives a ModelFileError naming the file, line and field.
include(GoogleTest)
add_executable(test_yaml_loader ${CMAKE_CURRENT_LIST_DIR}/test_yaml_loader.cpp)
target_link_libraries(test_yaml_loader
  PRIVATE hamilton_model GTest::gmock GTest::gtest_main hamilton_test_support hamilton_build_flags)
target_compile_definitions(test_yaml_loader
  PRIVATE HAMILTON_MODELS_DIR="${CMAKE_CURRENT_LIST_DIR}/../models")
gtest_discover_tests(test_yaml_loader DISCOVERY_TIMEOUT 60)
