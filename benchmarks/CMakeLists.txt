# Google Benchmark targets (option HAMILTON_BUILD_BENCHMARKS). Run:
#   cmake -S . -B build -DHAMILTON_BUILD_BENCHMARKS=ON && cmake --build build -j2
#   build/benchmarks/bench_step
add_executable(bench_step bench_step.cpp)
target_link_libraries(bench_step PRIVATE hamilton_model hamilton_schemes benchmark::benchmark
  hamilton_build_flags)
target_compile_definitions(bench_step PRIVATE
  HAMILTON_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
add_test(NAME bench_step_smoke COMMAND bench_step --benchmark_min_time=0.01)
set_tests_properties(bench_step_smoke PROPERTIES LABELS bench)
