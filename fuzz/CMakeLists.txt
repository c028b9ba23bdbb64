# libFuzzer targets (top-level option MORPH_BUILD_FUZZERS, Clang only). They
# link their own copy of the engine, built with libFuzzer's coverage
# instrumentation and ASan + UBSan, so the rest of the build is unchanged.
# `cmake --build DIR --target morph_fuzzers` builds just these; fuzz/run.sh runs
# them on the seed corpora in fuzz/corpus/<name>/.
find_package(TinyGLTF REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

set(morph_fuzz_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)

file(GLOB_RECURSE morph_fuzz_engine_sources CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/engine/src/*.cpp ${PROJECT_SOURCE_DIR}/io/src/*.cpp
     ${PROJECT_SOURCE_DIR}/tools/shapes/*.cpp)
add_library(morph_engine_fuzz STATIC ${morph_fuzz_engine_sources})
target_include_directories(morph_engine_fuzz PUBLIC ${PROJECT_SOURCE_DIR}/engine/include
  ${PROJECT_SOURCE_DIR}/engine/src ${PROJECT_SOURCE_DIR}/io/include ${PROJECT_SOURCE_DIR}/tools/shapes/include)
target_link_libraries(morph_engine_fuzz PUBLIC glm::glm SuiteSparse::CHOLMOD ${CMAKE_DL_LIBS}
  PRIVATE TinyGLTF::TinyGLTF Threads::Threads Eigen3::Eigen)
target_compile_options(morph_engine_fuzz PRIVATE -fsanitize=fuzzer-no-link ${morph_fuzz_sanitizers})

set(morph_fuzzers "")
foreach(name obj ply gltf plan weights)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE morph_engine_fuzz)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer ${morph_fuzz_sanitizers} -Wall -Wextra)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer ${morph_fuzz_sanitizers})
  list(APPEND morph_fuzzers fuzz_${name})
endforeach()
add_custom_target(morph_fuzzers DEPENDS ${morph_fuzzers})
