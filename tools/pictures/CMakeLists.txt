# The pictures (canvas, camera, rasteriser, the morph's film strip), a library
# so that the tests can link them without the CLI. They call the engine
# through its public headers only.
add_library(morph_pictures STATIC canvas.cpp camera.cpp raster.cpp filmstrip.cpp)
target_include_directories(morph_pictures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(morph_pictures PUBLIC morph_engine morph_vk_util PRIVATE morph_graphics_shaders)
target_compile_options(morph_pictures PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wno-missing-field-initializers>)
