# The CPU engine: mesh pair → Morph (method, plan) → CPU reference evaluation.
# No Vulkan, no file formats (io/). Public headers in include/morph/ (the core:
# morph.h, mesh.h, plan.h, plan_layout.h, evaluate.h, quality.h, rig.h,
# rig_layout.h, smooth_normals.h, status.h); the internal stages and the
# methods' builders under src/, one folder per idea (stages/, paper/, axis/,
# arap/, regions/), never installed.
find_package(Eigen3 REQUIRED NO_MODULE)
# CHOLMOD: the ARAP system's supernodal Cholesky (arap/system.cpp).
include(${PROJECT_SOURCE_DIR}/cmake/morph_cholmod.cmake)
if(NOT MORPH_CHOLMOD_FOUND)
  message(FATAL_ERROR "CHOLMOD (SuiteSparse) not found: on Debian, apt-get install libsuitesparse-dev (packages.txt)")
endif()

file(GLOB_RECURSE MORPH_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(morph_engine STATIC ${MORPH_ENGINE_SOURCES})
add_library(morph::engine ALIAS morph_engine)
target_include_directories(morph_engine
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
find_package(Threads REQUIRED)
target_link_libraries(morph_engine PUBLIC glm::glm PRIVATE Threads::Threads
  $<BUILD_INTERFACE:Eigen3::Eigen>  # header-only: nothing for consumers to link
  SuiteSparse::CHOLMOD              # linked by consumers of the static library too (morphConfig.cmake)
  ${CMAKE_DL_LIBS})                 # dlsym: CHOLMOD's OpenMP runtime (arap/system.cpp)

# The internal stages, for this project's own tests, benchmarks, fuzzers and
# conformance suite: the engine plus its src/ include path. Not installed.
add_library(morph_engine_internal INTERFACE)
target_include_directories(morph_engine_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(morph_engine_internal INTERFACE morph_engine Eigen3::Eigen)
target_compile_options(morph_engine PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>)
set_target_properties(morph_engine PROPERTIES POSITION_INDEPENDENT_CODE ON)
# evaluate.cpp's batch path must give the bits of the scalar reference (see
# there): no FMA contraction (on targets that have FMA, the two paths could
# fuse differently); sqrt without errno and no trapping-math, so that the
# branch-free lane loops have no control flow and GCC vectorises them. None of
# the three changes a computed value.
# The ARAP right-hand sides and triangular solves (arap/keys.cpp,
# arap/system.cpp) must give the same bits for one key and for several: no FMA
# contraction there either.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(src/evaluate.cpp PROPERTIES
    COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno;-fno-trapping-math")
  set_source_files_properties(src/arap/keys.cpp src/arap/system.cpp PROPERTIES
    COMPILE_OPTIONS "-ffp-contract=off")
endif()

if(MORPH_INSTALL)
# Install: the static library (exported as morph::engine, see cmake/install.cmake
# for the package config) and its headers.
include(GNUInstallDirs)
set_target_properties(morph_engine PROPERTIES EXPORT_NAME engine)
install(TARGETS morph_engine EXPORT morphTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/morph DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.h")
endif()
