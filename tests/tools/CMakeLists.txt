# The tools' units that need no device (label cpu): the camera of `morph render`.
add_executable(morph_tools_tests camera_test.cpp)
target_link_libraries(morph_tools_tests PRIVATE morph_pictures GTest::gtest_main)
gtest_discover_tests(morph_tools_tests PROPERTIES LABELS "cpu" DISCOVERY_TIMEOUT 60)
