# morph_io: mesh files and assets — OBJ, PLY and glTF readers, OBJ and glTF
# writers, rig files. Built on the engine's public headers only.
find_package(TinyGLTF REQUIRED)
find_package(nlohmann_json REQUIRED)
# meshoptimizer's quantisation (io/src/gltf_quantize.cpp): its header's inline
# meshopt_quantizeSnorm only, so nothing is linked and installs need nothing.
find_path(MESHOPTIMIZER_INCLUDE_DIR meshoptimizer.h REQUIRED)

file(GLOB MORPH_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(morph_io STATIC ${MORPH_IO_SOURCES})
add_library(morph::io ALIAS morph_io)
target_include_directories(morph_io PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(morph_io PUBLIC morph_engine PRIVATE TinyGLTF::TinyGLTF)
target_include_directories(morph_io PRIVATE ${MESHOPTIMIZER_INCLUDE_DIR})
target_compile_options(morph_io PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>)
set_target_properties(morph_io PROPERTIES POSITION_INDEPENDENT_CODE ON)

if(MORPH_INSTALL)
include(GNUInstallDirs)
set_target_properties(morph_io PROPERTIES EXPORT_NAME io)
install(TARGETS morph_io EXPORT morphTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/morph DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.h")
endif()
