# A consumer of morph, built the two ways a user would: against the source tree
# (-DMORPH_SOURCE_DIR=…, add_subdirectory) or against an installed package
# (find_package(morph), CMAKE_PREFIX_PATH at the install prefix). It plays a
# renderer: its own instance and device, with the system Vulkan loader. It
# also compiles and links the README's embedding example (readme_example.cmake).
cmake_minimum_required(VERSION 3.20)
project(morph_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(MORPH_SOURCE_DIR "" CACHE PATH "morph source tree to add_subdirectory (empty: find_package)")
if(MORPH_SOURCE_DIR)
  set(MORPH_BUILD_TESTS OFF CACHE BOOL "" FORCE)
  set(MORPH_BUILD_TOOLS OFF CACHE BOOL "" FORCE)
  set(MORPH_BUILD_BENCH OFF CACHE BOOL "" FORCE)
  # EXCLUDE_FROM_ALL: build only what this project links (not the volk context).
  add_subdirectory(${MORPH_SOURCE_DIR} morph EXCLUDE_FROM_ALL)
  set(how "add_subdirectory")
else()
  find_package(morph 0.1 REQUIRED)
  set(how "find_package")
endif()
# The host's own loader, which the library itself never links.
find_package(Vulkan REQUIRED)

add_executable(morph_consumer main.cpp)
target_link_libraries(morph_consumer PRIVATE morph::vk morph::io morph::engine Vulkan::Vulkan)
target_compile_definitions(morph_consumer PRIVATE MORPH_CONSUMER_HOW="${how}")

# The README's embedding example, as written there (not run: it needs a
# renderer around it).
set(MORPH_README "${CMAKE_CURRENT_SOURCE_DIR}/../../README.md" CACHE FILEPATH
    "README.md whose embedding example is compiled")
include(${CMAKE_CURRENT_SOURCE_DIR}/readme_example.cmake)
