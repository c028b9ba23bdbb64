find_package(benchmark REQUIRED)
add_executable(morph_bench plan_bench.cpp)
target_link_libraries(morph_bench PRIVATE morph_engine benchmark::benchmark)
