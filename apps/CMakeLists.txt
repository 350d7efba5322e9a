# The command line (multibody-sim) and, later, small examples of the
# embedding API.
add_subdirectory(multibody-sim)
add_subdirectory(examples)
