# The plan's part of report.json (morph/plan_report.h): written by `morph run`
# and `morph demo` (tools/cli/run_report.cpp) and given by the Python module's
# Morph.report, from this one implementation. Not part of the engine, not
# installed; position-independent for the module (a shared object).
find_package(nlohmann_json REQUIRED)
add_library(morph_report STATIC plan_report.cpp)
target_include_directories(morph_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(morph_report PUBLIC morph_engine nlohmann_json::nlohmann_json)
target_compile_options(morph_report PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>)
set_target_properties(morph_report PROPERTIES POSITION_INDEPENDENT_CODE ON)
