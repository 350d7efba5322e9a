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
