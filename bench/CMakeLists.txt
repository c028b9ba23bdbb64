find_package(benchmark REQUIRED)
add_executable(morph_bench plan_bench.cpp)
target_link_libraries(morph_bench PRIVATE morph_engine_internal morph_shapes morph_io benchmark::benchmark)
# Peak memory per vertex at 1M vertices (README "Memory").
add_executable(morph_memory_bench memory_bench.cpp)
target_link_libraries(morph_memory_bench PRIVATE morph_engine_internal morph_shapes morph_io morph_vk_util benchmark::benchmark)
# One-off builds in a fresh process (README "Measured", cold and warm heap).
add_executable(morph_first_builds first_builds.cpp)
target_link_libraries(morph_first_builds PRIVATE morph_engine_internal morph_shapes)
# ARAP create + three keys' shapes at 10k, 100k and 1M vertices (docs/measurements.md).
add_executable(morph_arap_bench arap_bench.cpp)
target_link_libraries(morph_arap_bench PRIVATE morph_engine_internal morph_shapes benchmark::benchmark)
# Where the keyed arcs' edge distortion comes from (a study, issue 12).
add_executable(morph_keyed_study keyed_study.cpp)
target_link_libraries(morph_keyed_study PRIVATE morph_engine_internal morph_shapes)
