add_library(multibody_sim_commands
  exit_codes.cpp
  run_setup.cpp
  run_command.cpp
  interrupt.cpp
  study_command.cpp
  check_command.cpp
  types_command.cpp
  summary_json.cpp
  gnuplot.cpp
  progress_bar.cpp
  study_run.cpp
  study_trajectory.cpp
  study_reference.cpp
  study_table.cpp
  study_plots.cpp
  sweep_command.cpp
  sweep_dispatch.cpp
  sweep_model_path.cpp
  sweep_mpi.cpp
  sweep_record.cpp
  sweep_run.cpp
  sweep_spec.cpp
  sweep_table.cpp
)
target_include_directories(multibody_sim_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(multibody_sim_commands
  PUBLIC hamilton_model hamilton_schemes nlohmann_json::nlohmann_json
  PRIVATE hamilton_build_flags yaml-cpp)
find_package(Threads REQUIRED)
target_link_libraries(multibody_sim_commands PRIVATE Threads::Threads)
# MPI is optional: without it `sweep` runs on threads only (docs/sweeps.md).
# Not in the sanitizer build: LeakSanitizer would report Open MPI's own
# allocations (tests/CMakeLists_sweep.cmake has the same condition).
option(HAMILTON_MPI "Build multibody-sim sweep with MPI when CMake finds it" ON)
if(HAMILTON_MPI AND NOT HAMILTON_SANITIZE)
  find_package(MPI COMPONENTS C)
endif()
if(MPI_C_FOUND)
  target_link_libraries(multibody_sim_commands PRIVATE MPI::MPI_C)
  target_compile_definitions(multibody_sim_commands PRIVATE HAMILTON_HAVE_MPI)
endif()

add_executable(multibody-sim main.cpp)
target_link_libraries(multibody-sim PRIVATE multibody_sim_commands CLI11::CLI11 hamilton_build_flags)
target_compile_definitions(multibody-sim PRIVATE HAMILTON_VERSION="${PROJECT_VERSION}")
target_link_libraries(multibody_sim_commands PUBLIC hamilton_api hamilton_viewer)
if(HAMILTON_PRECOMPILED_HEADERS)
  target_precompile_headers(multibody_sim_commands PRIVATE ${HAMILTON_PCH_HEADERS})
endif()
