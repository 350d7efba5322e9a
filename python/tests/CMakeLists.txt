# The pytest suite of the Python package, one ctest entry per file so that
# ctest -j runs them side by side. joint_trace is the C++ run the Python
# joint states are compared with bit for bit.
add_executable(joint_trace joint_trace.cpp)
target_link_libraries(joint_trace PRIVATE hamilton_api hamilton_build_flags)

file(GLOB hamilton_python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test_file IN LISTS hamilton_python_tests)
  get_filename_component(test_name ${test_file} NAME_WE)
  add_test(NAME python.${test_name}
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.${test_name} PROPERTIES LABELS python ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;HAMILTON_JOINT_TRACE=$<TARGET_FILE:joint_trace>;MULTIBODY_SIM=$<TARGET_FILE:multibody-sim>;HAMILTON_MODELS_DIR=${PROJECT_SOURCE_DIR}/models")
endforeach()

# The Python examples, briefly, so that they keep running.
set(example_dir ${PROJECT_SOURCE_DIR}/apps/examples/python)
set(example_out ${CMAKE_CURRENT_BINARY_DIR})
foreach(example
    "bowl_energy.py --duration 0.5 --out ${example_out}/bowl_energy.png"
    "ur5_pd_joint.py --duration 0.1"
    "double_pendulum_study.py --angles 2 --duration 0.5 --out ${example_out}/study.png")
  separate_arguments(example_args UNIX_COMMAND "${example}")
  list(POP_FRONT example_args example_file)
  get_filename_component(example_name ${example_file} NAME_WE)
  add_test(NAME python.example.${example_name}
    COMMAND ${Python3_EXECUTABLE} ${example_dir}/${example_file} ${example_args})
  set_tests_properties(python.example.${example_name} PROPERTIES LABELS python
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
endforeach()
