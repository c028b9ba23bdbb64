# The pictures (canvas, camera, rasteriser, the morph's film strip, line
# charts), a library so that the tests can link them without the CLI. They
# call the engine through its public headers only; the charts write their
# files with morph_io's writeFileAtomic.
add_library(morph_pictures STATIC canvas.cpp font.cpp colour_scale.cpp camera.cpp raster.cpp filmstrip.cpp chart.cpp)
target_include_directories(morph_pictures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(morph_pictures PUBLIC morph_engine morph_vk_util PRIVATE morph_graphics_shaders morph_io)
target_compile_options(morph_pictures PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wno-missing-field-initializers>)
