find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
# The pictures of the tools (canvas, camera, rasteriser, the morph's
# film strip), a library so that the tests can link them without the CLI.
add_library(morph_pictures STATIC canvas.cpp camera.cpp raster.cpp filmstrip.cpp)
target_include_directories(morph_pictures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(morph_pictures PUBLIC morph_engine morph_vk_context PRIVATE morph_graphics_shaders)
target_compile_options(morph_pictures PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wno-missing-field-initializers>)
add_executable(morph morph.cpp run.cpp morph_pair.cpp run_report.cpp demo.cpp output.cpp interrupt.cpp progress.cpp gpu_frames.cpp bench.cpp conformance.cpp plot.cpp render.cpp quality.cpp rig.cpp options.cpp)
target_link_libraries(morph PRIVATE morph_pictures morph_engine morph_vk_context CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(morph PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wno-missing-field-initializers>)
target_compile_definitions(morph PRIVATE MORPH_CASES_DIR="${PROJECT_SOURCE_DIR}/tests/cases")
