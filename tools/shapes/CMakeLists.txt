# Generated meshes (rods, cubes, capsules, grids): the demo's cases, the
# tests' and benchmarks' inputs. Not part of the engine, not installed.
add_library(morph_shapes STATIC shapes.cpp)
target_include_directories(morph_shapes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(morph_shapes PUBLIC morph_engine)
target_compile_options(morph_shapes PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>)
