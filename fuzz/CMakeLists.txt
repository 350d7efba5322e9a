# libFuzzer targets for the model loaders (HAMILTON_BUILD_FUZZERS, clang
# only; scripts/ci/fuzz.sh builds and runs them). The libraries they link
# carry the fuzzer's coverage instrumentation and AddressSanitizer through
# hamilton_build_flags (cmake/Warnings.cmake).
foreach(target fuzz_yaml_loader fuzz_urdf_loader)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE hamilton_model hamilton_build_flags)
  target_compile_definitions(${target}
    PRIVATE HAMILTON_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address)
endforeach()
