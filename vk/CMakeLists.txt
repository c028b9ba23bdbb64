# The Vulkan backend. morph_vk (include path morph/vk/, embed.h the
# embedder's header): the embeddable evaluator (no loader, no volk, no global
# vk* symbols). morph_vk_util (util/): what this project's own executables and
# tests add on top — the standalone context (compiles volk), whole frames on
# a device (gpu_frames.h), the conformance suite and its tolerances; embedders
# need not link it, and it is not installed.
find_package(Vulkan REQUIRED)
find_package(nlohmann_json REQUIRED)  # morph_vk_util reads driver manifests
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

set(MORPH_SHADER_DIR ${PROJECT_SOURCE_DIR}/shaders)
set(MORPH_GENERATED ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${MORPH_GENERATED}/shaders)
set(MORPH_SPIRV_FILES "")
set(MORPH_SHADER_HEADERS "")
set(MORPH_GRAPHICS_SHADER_HEADERS "")
# NAME.comp → NAME_comp.h (const uint32_t kNameComp[]; rig_linear → kRigLinearComp)
# and NAME.spv; the graphics stages NAME.vert|.frag → NAME_vert.h (kNameVert)
# and NAME_vert.spv.
foreach(file arc.comp arc_strided.comp arc_instances.comp lerp.comp copy.comp normals.comp normals_strided.comp rig.comp rig_linear.comp raster.vert raster.frag)
  get_filename_component(name ${file} NAME_WE)
  get_filename_component(stage ${file} LAST_EXT)
  string(SUBSTRING ${stage} 1 -1 stage)
  string(REPLACE "_" ";" parts "${name};${stage}")
  set(var k)
  foreach(part ${parts})
    string(SUBSTRING ${part} 0 1 first)
    string(TOUPPER ${first} first)
    string(SUBSTRING ${part} 1 -1 rest)
    string(APPEND var ${first}${rest})
  endforeach()
  set(header ${MORPH_GENERATED}/shaders/${name}_${stage}.h)
  if(stage STREQUAL "comp")
    set(spv ${MORPH_GENERATED}/shaders/${name}.spv)
  else()
    set(spv ${MORPH_GENERATED}/shaders/${name}_${stage}.spv)
  endif()
  add_custom_command(
    OUTPUT ${header} ${spv}
    COMMAND ${GLSLANG_VALIDATOR} --target-env vulkan1.1 -I${PROJECT_SOURCE_DIR}/engine/include
            -I${CMAKE_CURRENT_SOURCE_DIR}/include --depfile ${spv}.d --vn ${var}
            -o ${header} ${MORPH_SHADER_DIR}/${file}
    COMMAND ${GLSLANG_VALIDATOR} --target-env vulkan1.1 -I${PROJECT_SOURCE_DIR}/engine/include
            -I${CMAKE_CURRENT_SOURCE_DIR}/include -o ${spv} ${MORPH_SHADER_DIR}/${file}
    DEPENDS ${MORPH_SHADER_DIR}/${file}
    DEPFILE ${spv}.d
    COMMENT "glslangValidator ${file}"
    VERBATIM)
  if(stage STREQUAL "comp")
    list(APPEND MORPH_SHADER_HEADERS ${header})
  else()
    list(APPEND MORPH_GRAPHICS_SHADER_HEADERS ${header})
  endif()
  list(APPEND MORPH_SPIRV_FILES ${spv})
endforeach()
add_custom_target(morph_shaders DEPENDS ${MORPH_SHADER_HEADERS})
# The surface shaders of `morph render` (tools/pictures/raster.cpp): an interface
# target giving their generated headers and shaders/raster_interface.h.
add_custom_target(morph_graphics_shader_headers DEPENDS ${MORPH_GRAPHICS_SHADER_HEADERS})
add_library(morph_graphics_shaders INTERFACE)
target_include_directories(morph_graphics_shaders INTERFACE ${MORPH_GENERATED} ${MORPH_SHADER_DIR})
add_dependencies(morph_graphics_shaders morph_graphics_shader_headers)
set(MORPH_SPIRV_FILES ${MORPH_SPIRV_FILES} PARENT_SCOPE)

add_library(morph_vk STATIC src/embed.cpp src/vertex_layout.cpp src/instances.cpp src/rig.cpp src/resources.cpp src/device_block.cpp src/descriptor_frames.cpp ${MORPH_SHADER_HEADERS})
add_library(morph::vk ALIAS morph_vk)
target_include_directories(morph_vk PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${MORPH_GENERATED})
target_link_libraries(morph_vk PUBLIC morph_engine Vulkan::Headers)
# "{VK_STRUCTURE_TYPE_…}" zero-initialises the rest on purpose.
target_compile_options(morph_vk PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wno-missing-field-initializers>)
set_target_properties(morph_vk PROPERTIES POSITION_INDEPENDENT_CODE ON)

find_path(VOLK_INCLUDE_DIR volk.h volk.c REQUIRED)
add_library(morph_vk_util STATIC util/src/context.cpp util/src/conformance.cpp util/src/conformance_keyed.cpp
  util/src/case_file.cpp util/src/driver_files.cpp util/src/gpu_frames.cpp ${VOLK_INCLUDE_DIR}/volk.c)
target_include_directories(morph_vk_util PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/util/include)
# morph_shapes: the conformance suite's keyed plans are built on a generated capsule.
target_link_libraries(morph_vk_util PUBLIC morph_vk Vulkan::Headers ${CMAKE_DL_LIBS}
  PRIVATE morph_engine_internal morph_shapes nlohmann_json::nlohmann_json)
# Position-independent: the Python module (a shared object) links it for
# device="gpu" (morph/vk/gpu_frames.h). Hidden symbols: the module exports
# none of volk's (volkInitialize, …) to whatever else the interpreter loads.
set_target_properties(morph_vk_util PROPERTIES POSITION_INDEPENDENT_CODE ON
  C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

if(MORPH_INSTALL)
# Install: the embeddable library (exported as morph::vk) and its headers. The
# shaders are compiled into it, so no SPIR-V is installed. morph_vk_util
# (volk) is for this project's executables only: neither installed nor exported.
include(GNUInstallDirs)
set_target_properties(morph_vk PROPERTIES EXPORT_NAME vk)
install(TARGETS morph_vk EXPORT morphTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
# resources.h is the project's own helpers (compiled into morph_vk and used by
# the tools, but no part of the embedder's API): not installed.
install(DIRECTORY include/morph/vk DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/morph
  FILES_MATCHING PATTERN "*.h" PATTERN "resources.h" EXCLUDE)
endif()
