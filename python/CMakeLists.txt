# The Python package `hamilton`: pybind11 bindings of the embedding API
# (docs/python.md). Built into build/python/hamilton (PYTHONPATH=build/python)
# and installed by `cmake --install` into HAMILTON_PYTHON_INSTALL_DIR.
# The interpreter is Python3_EXECUTABLE (default /usr/bin/python3, Debian's,
# which has python3-numpy and python3-pybind11): the module is built for that
# Python's version and ABI only.

if(HAMILTON_PYTHON STREQUAL "AUTO" AND (HAMILTON_SANITIZE OR HAMILTON_BUILD_FUZZERS))
  # A sanitized module would need the sanitizer runtime preloaded into Python.
  message(STATUS "Python bindings: off in a sanitizer build")
  return()
endif()

set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy QUIET)
if(Python3_FOUND)
  # Debian's pybind11-dev installs its CMake package under /usr/lib/cmake;
  # python3-pybind11 says where its own is.
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pybind11; print(pybind11.get_cmake_dir())"
    OUTPUT_VARIABLE hamilton_pybind11_dir OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  find_package(pybind11 2.6 CONFIG QUIET HINTS ${hamilton_pybind11_dir})
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  if(HAMILTON_PYTHON STREQUAL "ON")
    message(FATAL_ERROR "HAMILTON_PYTHON=ON needs ${Python3_EXECUTABLE} with NumPy and pybind11: "
      "install the Debian packages python3-dev python3-numpy python3-pybind11 pybind11-dev "
      "(scripts/setup.sh), or point -DPython3_EXECUTABLE at a Python that has them")
  endif()
  message(STATUS "Python bindings: off (${Python3_EXECUTABLE} with NumPy and pybind11 not found; "
    "scripts/setup.sh installs them for /usr/bin/python3)")
  return()
endif()
message(STATUS "Python bindings: for ${Python3_EXECUTABLE} (${Python3_VERSION}), "
  "NumPy ${Python3_NumPy_VERSION}, pybind11 ${pybind11_VERSION}")

# The static libraries go into a shared module, so all of them are compiled
# position-independent (the core, loaders and API already are).
foreach(t hamilton_bodies hamilton_joints hamilton_effects hamilton_schemes)
  set_target_properties(${t} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endforeach()

set(HAMILTON_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/hamilton)
# NO_EXTRAS: no link-time optimization of the binding code (it only adds
# link time); the libraries it calls are optimized as everywhere.
pybind11_add_module(hamilton_python MODULE NO_EXTRAS
  src/module.cpp
  src/errors.cpp
  src/model.cpp
  src/simulation.cpp
  src/values.cpp
  src/trajectory.cpp
)
target_link_libraries(hamilton_python PRIVATE hamilton_api hamilton_build_flags)
# The static libraries' symbols stay inside the module: bound locally, their
# calls to each other are direct, not through the PLT (as in an executable),
# and nothing of them is exported to clash with another module.
target_link_options(hamilton_python PRIVATE -Wl,--exclude-libs,ALL)
set_target_properties(hamilton_python PROPERTIES OUTPUT_NAME _hamilton
  LIBRARY_OUTPUT_DIRECTORY ${HAMILTON_PYTHON_PACKAGE_DIR})

# The pure-Python part of the package next to the module, so that
# PYTHONPATH=build/python imports the package from the build tree.
set(hamilton_python_files __init__.py _errors.py __init__.pyi py.typed)
foreach(f IN LISTS hamilton_python_files)
  add_custom_command(TARGET hamilton_python POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/hamilton/${f}
      ${HAMILTON_PYTHON_PACKAGE_DIR}/${f})
endforeach()

# Install where the interpreter looks for packages when that is under the
# install prefix (Debian's Python and the prefix /usr/local:
# lib/python3.11/dist-packages), else into lib/pythonX.Y/site-packages of
# the prefix (then on PYTHONPATH); docs/python.md.
execute_process(COMMAND ${Python3_EXECUTABLE} -c
  "import os, sys, sysconfig; p = os.path.relpath(sysconfig.get_path('platlib'), sys.argv[1]); print(p if not p.startswith('..') else 'lib/python%d.%d/site-packages' % sys.version_info[:2])"
  ${CMAKE_INSTALL_PREFIX}
  OUTPUT_VARIABLE hamilton_python_site OUTPUT_STRIP_TRAILING_WHITESPACE)
set(HAMILTON_PYTHON_INSTALL_DIR ${hamilton_python_site} CACHE STRING
  "Where `cmake --install` puts the package hamilton, relative to the prefix")
# OPTIONAL: an install after building only some targets (scripts/ci/consumer.sh
# builds the C++ ones) skips the module when it was not built.
install(TARGETS hamilton_python LIBRARY DESTINATION ${HAMILTON_PYTHON_INSTALL_DIR}/hamilton
  OPTIONAL)
foreach(f IN LISTS hamilton_python_files)
  install(FILES hamilton/${f} DESTINATION ${HAMILTON_PYTHON_INSTALL_DIR}/hamilton)
endforeach()

if(HAMILTON_BUILD_TESTS)
  add_subdirectory(tests)
endif()
