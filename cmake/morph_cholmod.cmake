# CHOLMOD (SuiteSparse), the sparse Cholesky factorisation of the ARAP system
# (engine/src/arap/system.cpp), as the target SuiteSparse::CHOLMOD: from
# SuiteSparse's own package config where it has one (7.x and later), else
# from the header and library (Debian 12's SuiteSparse 5.12 has none; the
# package libsuitesparse-dev). The static morph::engine links it privately,
# so both the build (engine/CMakeLists.txt) and the installed package config
# (morphConfig.cmake, which installs this file beside it) include this file.
# Sets MORPH_CHOLMOD_FOUND.
if(NOT TARGET SuiteSparse::CHOLMOD)
  find_package(CHOLMOD CONFIG QUIET)
endif()
if(NOT TARGET SuiteSparse::CHOLMOD)
  find_path(MORPH_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
  find_library(MORPH_CHOLMOD_LIBRARY cholmod)
  if(MORPH_CHOLMOD_INCLUDE_DIR AND MORPH_CHOLMOD_LIBRARY)
    # GLOBAL: a project that adds morph with add_subdirectory links
    # morph::engine, and so this target, from its own directories.
    add_library(SuiteSparse::CHOLMOD UNKNOWN IMPORTED GLOBAL)
    set_target_properties(SuiteSparse::CHOLMOD PROPERTIES
      IMPORTED_LOCATION "${MORPH_CHOLMOD_LIBRARY}"
      INTERFACE_INCLUDE_DIRECTORIES "${MORPH_CHOLMOD_INCLUDE_DIR}")
  endif()
endif()
if(TARGET SuiteSparse::CHOLMOD)
  set(MORPH_CHOLMOD_FOUND TRUE)
else()
  set(MORPH_CHOLMOD_FOUND FALSE)
endif()
