# Google Benchmark targets (option HAMILTON_BUILD_BENCHMARKS). Run all with
#   scripts/bench.sh           (tables, the chain exponent and memory fits)
# or a smoke run with `ctest --test-dir build -L bench`.
add_executable(bench_step bench_step.cpp)
target_link_libraries(bench_step PRIVATE hamilton_model hamilton_schemes benchmark::benchmark
  hamilton_build_flags)
target_compile_definitions(bench_step PRIVATE
  HAMILTON_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
add_executable(chain_memory chain_memory.cpp)
target_link_libraries(chain_memory PRIVATE hamilton_model hamilton_build_flags)
# Smoke: every small benchmark once (the 1000- and 10000-link chains are left to bench.sh).
add_test(NAME bench_step_smoke COMMAND bench_step --benchmark_min_time=0.01
  "--benchmark_filter=^(BM_Endpoint|BM_Chain/(1|10|100)/|BM_ChainStorage|BM_ModelStorage|BM_Bowl)")
add_test(NAME bench_chain_memory_smoke COMMAND chain_memory 100 2)
set_tests_properties(bench_step_smoke bench_chain_memory_smoke PROPERTIES LABELS bench)

# The MuJoCo peer (option HAMILTON_BENCH_MUJOCO, off by default): MuJoCo is
# never a dependency of the library or the tests. Debian's mujocoConfig.cmake
# names /usr/include/libqhull_r/, which libmujoco-dev does not install; CMake
# refuses an imported target with a missing include directory, so the
# directories that exist are kept.
if(HAMILTON_BENCH_MUJOCO)
  find_package(mujoco 2.2 CONFIG)
  if(NOT mujoco_FOUND)
    message(FATAL_ERROR "HAMILTON_BENCH_MUJOCO: MuJoCo not found; on Debian: "
                        "apt-get install libmujoco-dev")
  endif()
  get_target_property(mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
  list(FILTER mujoco_includes EXCLUDE REGEX "libqhull_r")
  set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${mujoco_includes}")
  add_executable(mujoco_peer mujoco_peer.cpp mujoco_scene.cpp mjcf_from_model.cpp)
  target_link_libraries(mujoco_peer PRIVATE hamilton_model hamilton_schemes mujoco::mujoco
    hamilton_build_flags)
  target_compile_definitions(mujoco_peer PRIVATE
    HAMILTON_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
  # support/bilateral_model.hpp: the Panda with its joint limits off.
  target_include_directories(mujoco_peer PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  # Smoke: the small scenes, 50 ms runs, one short round (not a measurement).
  add_test(NAME bench_mujoco_peer_smoke COMMAND mujoco_peer --duration 0.05 --rounds 1
    --batch-seconds 0.001 --scenes S1,S2,S4,10-rod,UR5,Panda)
  set_tests_properties(bench_mujoco_peer_smoke PROPERTIES LABELS bench)
endif()
