find_package(GTest REQUIRED)
include(GoogleTest)

# One test file per engine file: tests/<name>_test.cpp.
file(GLOB MORPH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(morph_tests ${MORPH_TEST_SOURCES})
target_include_directories(morph_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(morph_tests PRIVATE morph_engine GTest::gtest_main)
target_compile_definitions(morph_tests PRIVATE
  MORPH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  MORPH_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
gtest_discover_tests(morph_tests PROPERTIES LABELS "cpu" DISCOVERY_TIMEOUT 60)

if(TARGET morph)
  add_subdirectory(cli)
endif()
add_subdirectory(gpu)
