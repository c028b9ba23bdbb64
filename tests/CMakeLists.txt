find_package(GTest REQUIRED)
include(GoogleTest)

# The tests mirror the source: engine/, io/ and shapes/ (the CPU libraries,
# one NAME_test.cpp per source file, all in morph_tests, label cpu), vk/ (the
# Vulkan backend and its util library), pictures/ (tools/pictures), cli/ (the
# morph executable), examples/ (the programs of examples/), consumer/ (label
# install, below); support/ holds what they share. Data: bad_input/ (the
# bad-input corpus), cases/ (the conformance edge cases), sanitizers/ (the
# sanitizer build's options).
add_subdirectory(support)

file(GLOB MORPH_TEST_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/engine/*_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/io/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/shapes/*_test.cpp)
add_executable(morph_tests ${MORPH_TEST_SOURCES})
target_link_libraries(morph_tests PRIVATE morph_test_support morph_engine_internal morph_shapes morph_io
                      GTest::gtest_main)
gtest_discover_tests(morph_tests PROPERTIES LABELS "cpu" DISCOVERY_TIMEOUT 60)

if(TARGET morph)
  add_subdirectory(cli)
  add_subdirectory(pictures)
endif()
add_subdirectory(vk)
add_subdirectory(examples)

# Label "install": a consumer project (tests/consumer) built against this tree
# both ways — the installed package (`cmake --install` of this build into
# consumer/install/prefix, then find_package(morph)) and add_subdirectory — and
# run: it creates its own device and checks GPU against CPU. Exit 77 (no Vulkan
# device) is a skip, unless MORPH_REQUIRE_GPU is set. Each build uses 2 jobs
# (PROCESSORS 2, so ctest -j2 runs nothing beside it).
find_program(MORPH_BASH bash REQUIRED)
string(REPLACE ";" "$<SEMICOLON>" morph_prefix_path "${CMAKE_PREFIX_PATH}")
set(morph_consumer_args
  source=${PROJECT_SOURCE_DIR} build=${PROJECT_BINARY_DIR} cmake=${CMAKE_COMMAND}
  "generator=${CMAKE_GENERATOR}" make=${CMAKE_MAKE_PROGRAM}
  cc=${CMAKE_C_COMPILER} cxx=${CMAKE_CXX_COMPILER} config=$<CONFIG> nm=${CMAKE_NM}
  "prefix_path=${morph_prefix_path}" toolchain=${CMAKE_TOOLCHAIN_FILE})
foreach(mode install subdir)
  if(mode STREQUAL "install")
    set(name install.consumer_find_package)
  else()
    set(name install.consumer_add_subdirectory)
  endif()
  add_test(NAME ${name}
    COMMAND ${MORPH_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.sh mode=${mode}
            work=${CMAKE_CURRENT_BINARY_DIR}/consumer/${mode} ${morph_consumer_args})
  set_tests_properties(${name} PROPERTIES LABELS "install" SKIP_RETURN_CODE 77
                       PROCESSORS 2 TIMEOUT 400)
endforeach()
