add_library(multibody_sim_commands
  exit_codes.cpp
  run_setup.cpp
  run_command.cpp
  study_command.cpp
  check_command.cpp
  summary_json.cpp
  gnuplot.cpp
  progress_bar.cpp
  study_run.cpp
  study_trajectory.cpp
  study_reference.cpp
  study_table.cpp
  study_plots.cpp
)
target_include_directories(multibody_sim_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(multibody_sim_commands
  PUBLIC hamilton_model hamilton_schemes nlohmann_json::nlohmann_json
  PRIVATE hamilton_build_flags)

add_executable(multibody-sim main.cpp)
target_link_libraries(multibody-sim PRIVATE multibody_sim_commands CLI11::CLI11 hamilton_build_flags)
target_link_libraries(multibody_sim_commands PUBLIC hamilton_api hamilton_viewer)
