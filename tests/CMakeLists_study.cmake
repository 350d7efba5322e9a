# `multibody-sim study --quick` on the bowl: its CSV and plots, and their
# numbers against known orders and conservation (test_study.cpp). The study
# runs once, as the fixture test study_quick_bowl; the checks read its output.
set(study_quick_dir ${CMAKE_CURRENT_BINARY_DIR}/study_quick_bowl)
add_test(NAME study_quick_bowl_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${study_quick_dir})
set_tests_properties(study_quick_bowl_clean PROPERTIES FIXTURES_SETUP study_quick_clean)
add_test(NAME study_quick_bowl COMMAND multibody-sim --log-level warn study
  ${PROJECT_SOURCE_DIR}/models/bowl.yaml --quick --out-dir ${study_quick_dir}
  --schemes endpoint,endpoint-o4,endpoint-o4-reduced,endpoint-adaptive,midpoint,implicit,cvode,cvode-bdf,ida)
set_tests_properties(study_quick_bowl PROPERTIES
  FIXTURES_REQUIRED study_quick_clean FIXTURES_SETUP study_quick)

add_executable(test_study ${CMAKE_CURRENT_LIST_DIR}/test_study.cpp)
target_link_libraries(test_study PRIVATE GTest::gtest_main hamilton_test_support hamilton_build_flags)
target_compile_definitions(test_study PRIVATE MULTIBODY_SIM="$<TARGET_FILE:multibody-sim>"
  MODELS_DIR="${PROJECT_SOURCE_DIR}/models" STUDY_QUICK_DIR="${study_quick_dir}")
add_dependencies(test_study multibody-sim)
gtest_discover_tests(test_study DISCOVERY_TIMEOUT 60
  PROPERTIES FIXTURES_REQUIRED study_quick)
