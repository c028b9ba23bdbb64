# tools/pictures (morph_pictures). Label cpu: the camera of `morph render`
# (morph_tools_tests, no device). Label gpu: the film strip and rasteriser
# (filmstrip.h, raster.h) on a validated Vulkan device (morph_render_tests).
add_executable(morph_tools_tests camera_test.cpp)
target_link_libraries(morph_tools_tests PRIVATE morph_pictures GTest::gtest_main)
gtest_discover_tests(morph_tools_tests PROPERTIES LABELS "cpu" DISCOVERY_TIMEOUT 60)

add_executable(morph_render_tests render_test.cpp title_and_diff_test.cpp)
target_link_libraries(morph_render_tests PRIVATE morph_test_support morph_pictures morph_shapes morph_io
                      GTest::gtest_main)
gtest_discover_tests(morph_render_tests PROPERTIES LABELS "gpu" DISCOVERY_TIMEOUT 60)
