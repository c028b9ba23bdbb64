# The example programs (examples/) as a user runs them. Label gpu: on lavapipe
# (the first Vulkan 1.3 device) with validation and synchronisation validation;
# any message fails. Skips (77) without a device, unless MORPH_REQUIRE_GPU is set.
if(TARGET morph_draw)
  add_executable(morph_png_stats png_stats.cpp)
  add_test(NAME examples.morph_draw
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/morph_draw.sh $<TARGET_FILE:morph_draw>
                   $<TARGET_FILE:morph_png_stats> ${CMAKE_CURRENT_BINARY_DIR}/morph_draw)
  set_tests_properties(examples.morph_draw PROPERTIES LABELS "gpu" TIMEOUT 120 SKIP_RETURN_CODE 77)
endif()
if(TARGET morph_crowd AND TARGET morph_png_stats)
  add_test(NAME examples.morph_crowd
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/morph_crowd.sh $<TARGET_FILE:morph_crowd>
                   $<TARGET_FILE:morph_png_stats> ${CMAKE_CURRENT_BINARY_DIR}/morph_crowd)
  set_tests_properties(examples.morph_crowd PROPERTIES LABELS "gpu" TIMEOUT 120 SKIP_RETURN_CODE 77)
endif()
