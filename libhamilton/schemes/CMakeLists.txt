# Schemes beyond the core's Hamilton's-law step: the minimal-coordinate
# implicit direct solution and the SUNDIALS baselines (CVODE, IDA).
add_library(hamilton_schemes
  implicit_scheme.cpp
  cvode_scheme.cpp
  ida_scheme.cpp
  sundials_support.cpp
  sundials_sparse.cpp
  sparse_derivatives.cpp
  scheme_factory.cpp
)
target_include_directories(hamilton_schemes PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>)
target_link_libraries(hamilton_schemes
  PUBLIC hamilton_core hamilton_bodies hamilton_joints hamilton_effects
  PRIVATE hamilton_build_flags)
# The SUNDIALS baselines; their headers stay out of the schemes' public headers.
target_link_libraries(hamilton_schemes PRIVATE
  SUNDIALS::cvode_shared SUNDIALS::ida_shared SUNDIALS::nvecserial_shared
  SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared
  SUNDIALS::sunnonlinsolfixedpoint_shared
  SUNDIALS::sunmatrixsparse_shared SUNDIALS::sunlinsolklu_shared SuiteSparse::KLU)
