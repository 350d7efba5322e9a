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
