# What the tests share (morph_test_support): common.h (π, pairOf, planOf,
# expectVecNear, the shared data folder), temp_dir.h (a fixture with a
# directory of its own), and the header-only io_fixture.h, rigid_turn.h,
# gpu_support.h and validated_context.h. Included as "support/NAME.h".
add_library(morph_test_support STATIC common.cpp temp_dir.cpp)
target_include_directories(morph_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(morph_test_support PUBLIC morph_engine GTest::gtest)
target_compile_definitions(morph_test_support PRIVATE
  MORPH_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
