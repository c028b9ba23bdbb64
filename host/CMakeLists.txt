# The Vulkan part. morph_vk: the embeddable evaluator (no loader, no volk, no
# global vk* symbols). morph_vk_context: the standalone context for
# executables (compiles volk).
find_package(Vulkan REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

set(MORPH_SHADER_DIR ${PROJECT_SOURCE_DIR}/shaders)
set(MORPH_GENERATED ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${MORPH_GENERATED}/shaders)
set(MORPH_SPIRV_FILES "")
set(MORPH_SHADER_HEADERS "")
foreach(name arc lerp copy normals rig rig_linear)
  # rig_linear → kRigLinearComp
  string(REPLACE "_" ";" parts ${name})
  set(var k)
  foreach(part ${parts})
    string(SUBSTRING ${part} 0 1 first)
    string(TOUPPER ${first} first)
    string(SUBSTRING ${part} 1 -1 rest)
    string(APPEND var ${first}${rest})
  endforeach()
  set(header ${MORPH_GENERATED}/shaders/${name}_comp.h)
  set(spv ${MORPH_GENERATED}/shaders/${name}.spv)
  add_custom_command(
    OUTPUT ${header} ${spv}
    COMMAND ${GLSLANG_VALIDATOR} --target-env vulkan1.1 -I${PROJECT_SOURCE_DIR}/engine/include
            -I${CMAKE_CURRENT_SOURCE_DIR}/include --depfile ${spv}.d --vn ${var}Comp
            -o ${header} ${MORPH_SHADER_DIR}/${name}.comp
    COMMAND ${GLSLANG_VALIDATOR} --target-env vulkan1.1 -I${PROJECT_SOURCE_DIR}/engine/include
            -I${CMAKE_CURRENT_SOURCE_DIR}/include -o ${spv} ${MORPH_SHADER_DIR}/${name}.comp
    DEPENDS ${MORPH_SHADER_DIR}/${name}.comp
    DEPFILE ${spv}.d
    COMMENT "glslangValidator ${name}.comp"
    VERBATIM)
  list(APPEND MORPH_SHADER_HEADERS ${header})
  list(APPEND MORPH_SPIRV_FILES ${spv})
endforeach()
add_custom_target(morph_shaders DEPENDS ${MORPH_SHADER_HEADERS})
set(MORPH_SPIRV_FILES ${MORPH_SPIRV_FILES} PARENT_SCOPE)

add_library(morph_vk STATIC src/embed.cpp src/rig.cpp ${MORPH_SHADER_HEADERS})
add_library(morph::vk ALIAS morph_vk)
target_include_directories(morph_vk PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${MORPH_GENERATED})
target_link_libraries(morph_vk PUBLIC morph_engine Vulkan::Headers)
# "{VK_STRUCTURE_TYPE_…}" zero-initialises the rest on purpose.
target_compile_options(morph_vk PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wno-missing-field-initializers>)
set_target_properties(morph_vk PROPERTIES POSITION_INDEPENDENT_CODE ON)

find_path(VOLK_INCLUDE_DIR volk.h volk.c REQUIRED)
add_library(morph_vk_context STATIC src/context.cpp src/conformance.cpp ${VOLK_INCLUDE_DIR}/volk.c)
target_link_libraries(morph_vk_context PUBLIC morph_vk Vulkan::Headers ${CMAKE_DL_LIBS})

if(MORPH_INSTALL)
# Install: the embeddable library (exported as morph::vk) and its headers. The
# shaders are compiled into it, so no SPIR-V is installed. morph_vk_context
# (volk) is for this project's executables only: neither installed nor exported.
include(GNUInstallDirs)
set_target_properties(morph_vk PROPERTIES EXPORT_NAME vk)
install(TARGETS morph_vk EXPORT morphTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
# context.h and conformance.h belong to morph_vk_context (volk; the project's
# own executables), which is not installed.
install(DIRECTORY include/morph/vk DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/morph
  FILES_MATCHING PATTERN "*.h" PATTERN "context.h" EXCLUDE PATTERN "conformance.h" EXCLUDE)
endif()
