# The README's embedding example compiled as a test: the one ```cpp fence
# between the lines <!-- embed-example:begin --> and <!-- embed-example:end -->
# of ${MORPH_README} becomes readme_example.cpp in the build tree, and
# morph_readme_example links it, as its own translation unit, with a main()
# that does nothing (readme_example_main.cpp). An object file on the link line
# must resolve every symbol it uses, so the example's functions compile and
# link against morph::vk and morph::engine exactly as the README shows them,
# without being called: the example needs a renderer's device to run.
# Configuring fails, naming the README, when the markers or the fence are not
# there; editing the README reconfigures.
set(begin_marker "<!-- embed-example:begin -->")
set(end_marker "<!-- embed-example:end -->")
if(NOT EXISTS "${MORPH_README}")
  message(FATAL_ERROR "readme_example: MORPH_README '${MORPH_README}' does not exist")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${MORPH_README}")
file(READ "${MORPH_README}" readme)
string(FIND "${readme}" "${begin_marker}" begin)
string(FIND "${readme}" "${begin_marker}" last_begin REVERSE)
string(FIND "${readme}" "${end_marker}" end)
string(FIND "${readme}" "${end_marker}" last_end REVERSE)
if(begin EQUAL -1 OR end LESS begin OR NOT begin EQUAL last_begin OR NOT end EQUAL last_end)
  message(FATAL_ERROR "readme_example: ${MORPH_README} must hold one '${begin_marker}' line followed by "
                      "one '${end_marker}' line around the embedding example")
endif()
string(LENGTH "${begin_marker}" length)
math(EXPR start "${begin} + ${length}")
math(EXPR length "${end} - ${start}")
string(SUBSTRING "${readme}" ${start} ${length} block)
# Exactly one fence: blank lines, ```cpp, the code, ```, blank lines.
string(REGEX REPLACE "\r" "" block "${block}")
set(code "")
if(block MATCHES "^[ \t\n]*```cpp[ \t]*\n(.*)\n```[ \t\n]*$")
  set(code "${CMAKE_MATCH_1}")
endif()
if(code STREQUAL "" OR code MATCHES "```")
  message(FATAL_ERROR "readme_example: the text between '${begin_marker}' and '${end_marker}' in "
                      "${MORPH_README} must be one ```cpp fenced block")
endif()
set(code "// Extracted from ${MORPH_README} by tests/consumer/readme_example.cmake; edit it there.\n${code}\n")
# Written only when it changed, so that a reconfigure rebuilds nothing.
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/readme_example.cpp.new" "${code}")
configure_file("${CMAKE_CURRENT_BINARY_DIR}/readme_example.cpp.new" "${CMAKE_CURRENT_BINARY_DIR}/readme_example.cpp"
               COPYONLY)

add_executable(morph_readme_example ${CMAKE_CURRENT_BINARY_DIR}/readme_example.cpp
                                    ${CMAKE_CURRENT_LIST_DIR}/readme_example_main.cpp)
# What the README's CMake section tells a user to link: no loader (the
# example calls no vk* function itself).
target_link_libraries(morph_readme_example PRIVATE morph::vk morph::engine)
