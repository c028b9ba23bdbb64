cmake_minimum_required(VERSION 3.21)
project(morph VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MORPH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MORPH_BUILD_TOOLS "Build the morph command line" ON)
option(MORPH_BUILD_BENCH "Build the Google Benchmark programs" ON)
# examples/: morph_draw, a renderer embedding morph (needs volk, libstb-dev and
# glslangValidator besides what vk/ needs). Off when morph is a subproject.
option(MORPH_BUILD_EXAMPLES "Build the example programs in examples/" ${PROJECT_IS_TOP_LEVEL})
option(MORPH_BUILD_PYTHON "Build the morph Python module (python/; skipped with a message without pybind11, python3-dev)" ${PROJECT_IS_TOP_LEVEL})
# Off by default when morph is added to another project with add_subdirectory.
option(MORPH_INSTALL "Generate install rules and the morph package config" ${PROJECT_IS_TOP_LEVEL})

# AddressSanitizer + UndefinedBehaviorSanitizer for the whole tree (GCC or
# Clang): every finding aborts the test that hit it. See README "Hardening".
option(MORPH_SANITIZE "Build everything with -fsanitize=address,undefined" OFF)
if(MORPH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer targets in fuzz/ (Clang only: CC=clang CXX=clang++). See README "Hardening".
option(MORPH_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (Clang only)" OFF)

find_package(glm REQUIRED)

add_subdirectory(engine)
add_subdirectory(io)
# The generated meshes: the demo's, the tests' and the benchmarks' inputs, and
# the keyed plans of vk/'s conformance suite (morph_vk_util, always built).
add_subdirectory(tools/shapes)
add_subdirectory(vk)
# report.json's plan fields (morph/plan_report.h): the CLI's and the Python module's.
if(MORPH_BUILD_TOOLS OR MORPH_BUILD_PYTHON)
  add_subdirectory(tools/report)
endif()
if(MORPH_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(MORPH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(MORPH_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(MORPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MORPH_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(MORPH_INSTALL)
  include(cmake/install.cmake)
endif()
if(MORPH_SANITIZE)
  # ctest gives every test the sanitizer options and LeakSanitizer suppressions
  # of tests/sanitizers/; the executables that create Vulkan instances keep the
  # layer and the driver loaded so that leak reports can name them.
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
               ${PROJECT_SOURCE_DIR}/tests/sanitizers/environment.cmake)
  foreach(exe morph_gpu_tests morph_render_tests morph morph_draw morph_crowd)
    if(TARGET ${exe})
      target_sources(${exe} PRIVATE ${PROJECT_SOURCE_DIR}/tests/sanitizers/keep_vulkan_libraries.cpp)
    endif()
  endforeach()
endif()
if(MORPH_BUILD_FUZZERS)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_subdirectory(fuzz)
  else()
    message(WARNING "MORPH_BUILD_FUZZERS needs Clang (CXX=clang++): no fuzzers built")
  endif()
endif()
