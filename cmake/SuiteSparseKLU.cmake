# SuiteSparse KLU (sparse LU of the Newton matrix). Debian ships no CMake
# config for it, so it is found by header and library; defines the imported
# target SuiteSparse::KLU when found. Used by the build and by the installed
# libhamiltonConfig.cmake.
if(NOT TARGET SuiteSparse::KLU)
  find_path(KLU_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse)
  find_library(KLU_LIBRARY klu)
  find_library(AMD_LIBRARY amd)
  find_library(COLAMD_LIBRARY colamd)
  find_library(BTF_LIBRARY btf)
  find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig)
  if(KLU_INCLUDE_DIR AND KLU_LIBRARY)
    add_library(SuiteSparse::KLU INTERFACE IMPORTED)
    target_include_directories(SuiteSparse::KLU INTERFACE ${KLU_INCLUDE_DIR})
    target_link_libraries(SuiteSparse::KLU INTERFACE ${KLU_LIBRARY} ${AMD_LIBRARY}
      ${COLAMD_LIBRARY} ${BTF_LIBRARY} ${SUITESPARSECONFIG_LIBRARY})
  endif()
endif()
