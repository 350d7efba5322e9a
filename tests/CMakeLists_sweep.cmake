# `multibody-sim sweep` through its command line (test_sweep.cpp). With MPI
# found, SweepMpi.* also runs the sweep under `mpirun -n 2` (label `mpi`: as
# root, oversubscribing the 2 cores of CI, shared memory only; not in the
# sanitizer build, which has no MPI: its leak check would report Open MPI's
# own allocations). SweepLong.* (a killed and resumed sweep, a few seconds in
# Release) has the label `long`, as the other suites' *Long tests.
add_executable(test_sweep ${CMAKE_CURRENT_LIST_DIR}/test_sweep.cpp)
target_link_libraries(test_sweep PRIVATE nlohmann_json::nlohmann_json GTest::gmock
  GTest::gtest_main hamilton_test_support hamilton_build_flags)
target_compile_definitions(test_sweep PRIVATE MULTIBODY_SIM="$<TARGET_FILE:multibody-sim>"
  MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
add_dependencies(test_sweep multibody-sim)
if(HAMILTON_MPI AND NOT HAMILTON_SANITIZE)
  find_package(MPI COMPONENTS C QUIET)
endif()
if(MPI_C_FOUND AND MPIEXEC_EXECUTABLE)
  target_compile_definitions(test_sweep PRIVATE MPIEXEC="${MPIEXEC_EXECUTABLE}"
    MPIEXEC_FLAGS="--allow-run-as-root --oversubscribe --mca btl self,vader")
endif()
gtest_discover_tests(test_sweep TEST_FILTER "-SweepMpi.*:SweepLong.*" DISCOVERY_TIMEOUT 60)
gtest_discover_tests(test_sweep TEST_FILTER "SweepLong.*" DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS long TIMEOUT 600)
gtest_discover_tests(test_sweep TEST_FILTER "SweepMpi.*" DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS mpi)
