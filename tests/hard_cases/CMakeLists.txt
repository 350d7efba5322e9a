# The hard cases of docs/stability.md. Short variants run in the suite:
# test_hard_cases also under the sanitizers (at a twentieth of the length);
# test_hard_cases_long (the falling chains) carries the label `long`, which
# the sanitizer suite leaves out. -DHAMILTON_STABILITY_FULL=ON adds every
# case at full length under the label `stability-full`:
#   ctest --test-dir build -L stability-full
hamilton_test(test_hard_cases test_hard_cases.cpp)

add_executable(test_hard_cases_long test_hard_cases_long.cpp)
target_link_libraries(test_hard_cases_long PRIVATE hamilton_model hamilton_schemes
  GTest::gtest_main hamilton_build_flags)
target_compile_definitions(test_hard_cases_long PRIVATE
  HAMILTON_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
target_include_directories(test_hard_cases_long PRIVATE ${PROJECT_SOURCE_DIR}/tests)
gtest_discover_tests(test_hard_cases_long DISCOVERY_TIMEOUT 60 PROPERTIES LABELS long TIMEOUT 600)

option(HAMILTON_STABILITY_FULL "Add the full-length hard cases (label stability-full)" OFF)
if(HAMILTON_STABILITY_FULL)
  foreach(exe test_hard_cases test_hard_cases_long)
    gtest_discover_tests(${exe} TEST_PREFIX "full." DISCOVERY_TIMEOUT 60
      PROPERTIES LABELS stability-full ENVIRONMENT HAMILTON_STABILITY_FULL=1 TIMEOUT 7200)
  endforeach()
endif()

# The same cases on the composed 4th-order step and on the adaptive step
# (HAMILTON_HARD_CASE_STEP, hard_case_support.hpp). Order 4 in the suite (3 s),
# the falling chains and every adaptive case (rtol 1e-8 resolves the fast
# modes) under the label `long`. The adaptive stiff spring chain runs 1 s
# (2.4e4 steps), its energy bound growing with the square root of the steps.
set(hard_cases_on_other_steps
  "HardCase.FourBarThroughToggle:HardCase.MassRatio1e6:HardCase.ChaoticDoublePendulum:HardCase.StiffSpringChain")
gtest_discover_tests(test_hard_cases TEST_PREFIX "order4." DISCOVERY_TIMEOUT 60
  TEST_FILTER "${hard_cases_on_other_steps}"
  PROPERTIES ENVIRONMENT HAMILTON_HARD_CASE_STEP=order4)
gtest_discover_tests(test_hard_cases TEST_PREFIX "adaptive." DISCOVERY_TIMEOUT 60
  TEST_FILTER "${hard_cases_on_other_steps}"
  PROPERTIES LABELS long TIMEOUT 600 ENVIRONMENT HAMILTON_HARD_CASE_STEP=adaptive)
# Every case on the reduced unknowns (simulation.formulation: reduced).
gtest_discover_tests(test_hard_cases TEST_PREFIX "reduced." DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT HAMILTON_HARD_CASE_STEP=reduced)
# The falling chains on the reduced unknowns too (along the tree: 0.3 s for N = 10, 0.5 s for N = 50).
foreach(step order4 adaptive reduced)
  gtest_discover_tests(test_hard_cases_long TEST_PREFIX "${step}." DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS long TIMEOUT 600 ENVIRONMENT HAMILTON_HARD_CASE_STEP=${step})
endforeach()
