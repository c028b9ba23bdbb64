# examples/morph_crowd: a crowd of one morph, 64 members each at its own t, in
# one instance call per frame (main.cpp). Builds inside the morph tree
# (examples/CMakeLists.txt) or on its own against an installed morph:
#
#   cmake -S examples/morph_crowd -B build-crowd -DCMAKE_PREFIX_PATH=/opt/morph
#
# Needs what morph_draw needs (volk, stb, glm, glslangValidator) and its
# renderer.h and meshes, beside this folder.
cmake_minimum_required(VERSION 3.20)
project(morph_crowd LANGUAGES C CXX)
if(NOT TARGET morph::vk)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  find_package(morph 0.1 REQUIRED)
endif()
find_package(Vulkan REQUIRED)
find_path(MORPH_CROWD_VOLK_DIR volk.h volk.c REQUIRED)
find_path(MORPH_CROWD_STB_DIR stb/stb_image_write.h REQUIRED)
find_program(MORPH_CROWD_GLSLANG glslangValidator REQUIRED)
set(draw ${CMAKE_CURRENT_SOURCE_DIR}/../morph_draw)

set(shaders "")
foreach(stage vert frag)
  string(SUBSTRING ${stage} 0 1 first)
  string(TOUPPER ${first} first)
  string(SUBSTRING ${stage} 1 -1 rest)
  set(header ${CMAKE_CURRENT_BINARY_DIR}/crowd_${stage}.h)
  add_custom_command(OUTPUT ${header}
    COMMAND ${MORPH_CROWD_GLSLANG} --target-env vulkan1.3 --vn kCrowd${first}${rest} -o ${header}
            ${CMAKE_CURRENT_SOURCE_DIR}/crowd.${stage}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/crowd.${stage}
    COMMENT "glslangValidator crowd.${stage}" VERBATIM)
  list(APPEND shaders ${header})
endforeach()

add_executable(morph_crowd main.cpp ${MORPH_CROWD_VOLK_DIR}/volk.c ${shaders})
target_include_directories(morph_crowd PRIVATE ${CMAKE_CURRENT_BINARY_DIR} ${draw} ${MORPH_CROWD_VOLK_DIR}
                                               ${MORPH_CROWD_STB_DIR})
target_link_libraries(morph_crowd PRIVATE morph::vk morph::io morph::engine Vulkan::Headers ${CMAKE_DL_LIBS})
target_compile_options(morph_crowd PRIVATE
  $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>:-Wall -Wextra -Wno-missing-field-initializers>)
target_compile_definitions(morph_crowd PRIVATE MORPH_CROWD_FROM="${draw}/arm_straight.obj"
                                               MORPH_CROWD_TO="${draw}/arm_bent.obj")
