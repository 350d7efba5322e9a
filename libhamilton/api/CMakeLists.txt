# The embedding API (hamilton/simulation.hpp): a model and a scheme behind
# one object, joint reaction forces, and the host's input loads.
add_library(hamilton_api
  body_pose.cpp
  input_load.cpp
  joint_csv_writer.cpp
  pose_csv_writer.cpp
  reaction_csv_writer.cpp
  reaction_forces.cpp
  simulation.cpp
)
target_link_libraries(hamilton_api
  PUBLIC hamilton_core hamilton_model hamilton_schemes
  PRIVATE hamilton_build_flags)
set_target_properties(hamilton_api PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(libhamilton::hamilton_api ALIAS hamilton_api)
