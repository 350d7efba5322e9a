# The core: component interfaces, System, the step equations of Hamilton's
# law, Newton, the Jacobian storage, the simulator and its metrics.
add_library(hamilton_core
  src/body.cpp
  src/constraint.cpp
  src/csv_writer.cpp
  src/output_file.cpp
  src/particle_on_surface.cpp
  src/discrete_gradient.cpp
  src/element.cpp
  src/energy_account.cpp
  src/errors.cpp
  src/hamilton_scheme.cpp
  src/step_assembler.cpp
  src/composition.cpp
  src/composed_scheme.cpp
  src/contact_scheme.cpp
  src/unilateral_guard.cpp
  src/impact_law.cpp
  src/non_negative_least_squares.cpp
  src/coulomb_friction.cpp
  src/adaptive_scheme.cpp
  src/initial_conditions.cpp
  src/jacobian_matrix.cpp
  src/small_dense_lu.cpp
  src/block_factorization.cpp
  src/unknown_blocks.cpp
  src/klu_factorization.cpp
  src/logging.cpp
  src/metrics.cpp
  src/increment_history.cpp
  src/step_means.cpp
  src/stage_corrections.cpp
  src/newton.cpp
  src/potential.cpp
  src/redundancy.cpp
  src/rotation.cpp
  src/saddle_point_system.cpp
  src/scheme.cpp
  src/structural_pattern.cpp
  src/interval_stepper.cpp
  src/simulator.cpp
  src/step_failure.cpp
  src/system.cpp
  src/null_space.cpp
  src/reduced_scheme.cpp
  src/tree_recursion.cpp
  src/kinematic_loops.cpp
)
target_include_directories(hamilton_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(hamilton_core
  PUBLIC Eigen3::Eigen spdlog::spdlog
  PRIVATE SuiteSparse::KLU hamilton_build_flags)
set_target_properties(hamilton_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(HAMILTON_PRECOMPILED_HEADERS)
  target_precompile_headers(hamilton_core PRIVATE ${HAMILTON_PCH_HEADERS})
endif()
