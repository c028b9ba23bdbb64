# examples/morph_draw: a renderer that embeds morph (main.cpp). Builds inside
# the morph tree (examples/CMakeLists.txt) or on its own against an installed
# morph:
#
#   cmake -S examples/morph_draw -B build-draw -DCMAKE_PREFIX_PATH=/opt/morph
#
# It needs, besides morph: volk (Debian: libvulkan-volk-dev), stb_image_write
# (libstb-dev), glm, and glslangValidator (glslang-tools) for its two shaders.
cmake_minimum_required(VERSION 3.20)
project(morph_draw LANGUAGES C CXX)
if(NOT TARGET morph::vk)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  find_package(morph 0.1 REQUIRED)
endif()
find_package(Vulkan REQUIRED)  # the headers; volk loads the library at run time
find_path(MORPH_DRAW_VOLK_DIR volk.h volk.c REQUIRED)
find_path(MORPH_DRAW_STB_DIR stb/stb_image_write.h REQUIRED)
find_program(MORPH_DRAW_GLSLANG glslangValidator REQUIRED)

# draw.vert → draw_vert.h (const uint32_t kDrawVert[]), draw.frag → draw_frag.h.
set(shaders "")
foreach(stage vert frag)
  string(SUBSTRING ${stage} 0 1 first)
  string(TOUPPER ${first} first)
  string(SUBSTRING ${stage} 1 -1 rest)
  set(header ${CMAKE_CURRENT_BINARY_DIR}/draw_${stage}.h)
  add_custom_command(OUTPUT ${header}
    COMMAND ${MORPH_DRAW_GLSLANG} --target-env vulkan1.3 --vn kDraw${first}${rest} -o ${header}
            ${CMAKE_CURRENT_SOURCE_DIR}/draw.${stage}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/draw.${stage}
    COMMENT "glslangValidator draw.${stage}" VERBATIM)
  list(APPEND shaders ${header})
endforeach()

add_executable(morph_draw main.cpp ${MORPH_DRAW_VOLK_DIR}/volk.c ${shaders})
target_include_directories(morph_draw PRIVATE ${CMAKE_CURRENT_BINARY_DIR} ${MORPH_DRAW_VOLK_DIR} ${MORPH_DRAW_STB_DIR})
# volk.c loads libvulkan with dlopen: no Vulkan loader on the link line.
target_link_libraries(morph_draw PRIVATE morph::vk morph::io morph::engine Vulkan::Headers ${CMAKE_DL_LIBS})
# "{VK_STRUCTURE_TYPE_…}" zero-initialises the rest on purpose.
target_compile_options(morph_draw PRIVATE
  $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>:-Wall -Wextra -Wno-missing-field-initializers>)
# The default meshes: the two arms beside this file (make_arms.py wrote them).
target_compile_definitions(morph_draw PRIVATE MORPH_DRAW_FROM="${CMAKE_CURRENT_SOURCE_DIR}/arm_straight.obj"
                                              MORPH_DRAW_TO="${CMAKE_CURRENT_SOURCE_DIR}/arm_bent.obj")
