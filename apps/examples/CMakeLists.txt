# Examples of the embedding API (docs/api.md). Built by the main build, so
# they keep compiling, and by tests/consumer/ against the installed package
# (scripts/ci/consumer.sh); in both cases they link libhamilton::hamilton_api.
foreach(example bowl_in_code urdf_pd_control bowl_sweep)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE libhamilton::hamilton_api)
  if(TARGET hamilton_build_flags)
    target_link_libraries(${example} PRIVATE hamilton_build_flags)
  endif()
endforeach()
find_package(Threads REQUIRED)
target_link_libraries(bowl_sweep PRIVATE Threads::Threads)
