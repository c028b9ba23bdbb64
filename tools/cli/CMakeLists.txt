# The morph command: each subcommand parses its options, makes a Morph
# (morph/morph.h), loops over frames and writes.
add_executable(morph morph.cpp run.cpp morph_pair.cpp run_report.cpp demo.cpp output.cpp interrupt.cpp
  progress.cpp bench.cpp bench_timing.cpp bench_inputs.cpp bench_plans.cpp bench_instances.cpp bench_rig.cpp bench_report.cpp
  conformance.cpp plot.cpp render.cpp quality.cpp rig.cpp options.cpp)
target_sources(morph PRIVATE output_commit.cpp)  # how every output reaches the disk (docs/outputs.md)
target_link_libraries(morph PRIVATE morph_pictures morph_report morph_shapes morph_io morph_engine morph_vk_util
  CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(morph PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wno-missing-field-initializers>)
set_target_properties(morph PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tools)  # build/tools/morph, as the docs say
target_compile_definitions(morph PRIVATE MORPH_VERSION="${PROJECT_VERSION}")  # morph --version
if(MORPH_INSTALL)
  include(GNUInstallDirs)
  install(TARGETS morph RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})  # PREFIX/bin/morph
endif()
