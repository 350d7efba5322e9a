# The 3-D player (viewer), the command line (multibody-sim) and, later, small examples of the
# embedding API.
add_subdirectory(viewer)
add_subdirectory(multibody-sim)
add_subdirectory(examples)
