# The Vulkan backend (vk/, morph_vk) and its util library (vk/util,
# morph_vk_util: context, conformance suite, tolerances). Label gpu: lavapipe
# by default, validation layers on.
add_executable(morph_gpu_tests gpu_test.cpp conformance_test.cpp device_fault_test.cpp rig_gpu_test.cpp
  resources_test.cpp upload_test.cpp host_allocator_test.cpp embed_options_test.cpp
  descriptor_fallback_test.cpp interleaved_test.cpp instances_test.cpp)
target_link_libraries(morph_gpu_tests PRIVATE morph_test_support morph_vk_util morph_engine_internal morph_shapes
                      morph_io GTest::gtest_main)
target_compile_definitions(morph_gpu_tests PRIVATE MORPH_CASES_DIR="${PROJECT_SOURCE_DIR}/tests/cases")
gtest_discover_tests(morph_gpu_tests PROPERTIES LABELS "gpu" DISCOVERY_TIMEOUT 60)

# Every SPIR-V module passes spirv-val.
find_program(SPIRV_VAL spirv-val REQUIRED)
foreach(spv ${MORPH_SPIRV_FILES})
  get_filename_component(name ${spv} NAME_WE)
  add_test(NAME spirv-val.${name} COMMAND ${SPIRV_VAL} --target-env vulkan1.1 ${spv})
  set_tests_properties(spirv-val.${name} PROPERTIES LABELS "gpu")
endforeach()

# The embeddable library defines and needs no global vk* symbol.
add_test(NAME morph_vk.no_global_vk_symbols
         COMMAND sh -c "! nm -C $<TARGET_FILE:morph_vk> | grep -E ' [TUDBW] vk[A-Z]'")
set_tests_properties(morph_vk.no_global_vk_symbols PROPERTIES LABELS "gpu")
