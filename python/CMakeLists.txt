# `import morph`: the Python module over the public Morph API (docs/python.md).
# A pybind11 extension, built against Debian's Python 3 (/usr/bin/python3) —
# not whatever python3 comes first on PATH (a pyenv or a venv), whose headers
# and ABI may differ from the interpreter the tests and users run. Give
# -DPython3_EXECUTABLE=/path/to/python3 to build for another interpreter.
# Needs pybind11-dev and python3-dev; numpy (python3-numpy) at run time,
# pytest (python3-pytest) for the tests. Without pybind11 or the Python
# development files nothing is built here, with a message. The C++ libraries
# do not depend on anything here.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "morph Python module: not built (needs python3-dev and pybind11-dev; "
                 "Python3_FOUND=${Python3_FOUND}, pybind11_FOUND=${pybind11_FOUND})")
  return()
endif()
message(STATUS "morph Python module: for ${Python3_EXECUTABLE} (${Python3_VERSION}), pybind11 ${pybind11_VERSION}")

# NO_EXTRAS: no link-time optimisation (it would only cover this folder's few
# files, at the price of a serial LTO step in every build), and the module
# keeps its symbols (strip is for packagers).
pybind11_add_module(morph_python MODULE NO_EXTRAS
  src/module.cpp src/arrays.cpp src/options.cpp src/morph_object.cpp src/report.cpp src/rig_object.cpp src/device.cpp)
target_link_libraries(morph_python PRIVATE morph_report morph_io morph_engine morph_vk_util)
target_compile_options(morph_python PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
target_compile_definitions(morph_python PRIVATE MORPH_VERSION="${PROJECT_VERSION}")
# The module is `morph` (morph.cpython-…so) in build/python, beside its stub,
# so that PYTHONPATH=build/python python3 -c "import morph" works.
set_target_properties(morph_python PROPERTIES OUTPUT_NAME morph
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
configure_file(morph.pyi ${CMAKE_CURRENT_BINARY_DIR}/morph.pyi COPYONLY)

if(MORPH_INSTALL)
  # Where Debian's python3 looks: /usr/lib/python3/dist-packages for the
  # prefix /usr, PREFIX/lib/python3.X/dist-packages for any other (such as
  # /usr/local). Relative paths are under CMAKE_INSTALL_PREFIX.
  if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
    set(morph_python_dir lib/python3/dist-packages)
  else()
    set(morph_python_dir lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)
  endif()
  set(MORPH_PYTHON_INSTALL_DIR ${morph_python_dir} CACHE STRING
      "Where `cmake --install` puts the morph Python module and its stub")
  install(TARGETS morph_python LIBRARY DESTINATION ${MORPH_PYTHON_INSTALL_DIR})
  install(FILES morph.pyi DESTINATION ${MORPH_PYTHON_INSTALL_DIR})
endif()

# A tiny C++ loop timing Morph::frame, the baseline of docs/python.md's timing
# (python/bench/time_frame.py runs both in one process tree).
if(MORPH_BUILD_BENCH)
  add_executable(morph_python_frame_timing bench/frame_timing.cpp)
  target_link_libraries(morph_python_frame_timing PRIVATE morph_io morph_engine)
endif()

# The tests: one ctest test per pytest file, python.<file>, label cpu (gpu
# for test_device.py), run by
# this interpreter with PYTHONPATH at the module. MORPH_EXE (the morph
# command, for comparing frames with `morph run`'s) and MORPH_SHARED_DATA
# (../shared/data: the ICT face kit) reach pytest through the environment.
# In a sanitizer build (MORPH_SANITIZE, g++) the interpreter, which is not
# instrumented, gets the ASan runtime preloaded and no leak check (Python
# keeps much of its memory to the end); the tests that measure memory skip.
if(MORPH_BUILD_TESTS)
  set(morph_python_env PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR} PYTHONDONTWRITEBYTECODE=1
      MORPH_SHARED_DATA=${PROJECT_SOURCE_DIR}/../shared/data)
  if(TARGET morph)
    list(APPEND morph_python_env MORPH_EXE=$<TARGET_FILE:morph>)
  endif()
  set(morph_python_tests ON)
  if(MORPH_SANITIZE)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      # libstdc++ too: python3 does not link it, and ASan's __cxa_throw
      # interceptor must find the real one when it starts, or the first C++
      # exception (every ValueError) aborts.
      execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                      OUTPUT_VARIABLE morph_asan OUTPUT_STRIP_TRAILING_WHITESPACE)
      execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so.6
                      OUTPUT_VARIABLE morph_libstdcxx OUTPUT_STRIP_TRAILING_WHITESPACE)
      list(APPEND morph_python_env "LD_PRELOAD=${morph_asan} ${morph_libstdcxx}" ASAN_OPTIONS=detect_leaks=0
           MORPH_PYTHON_SANITIZED=1)
    else()
      message(STATUS "morph Python module: no tests in a sanitizer build with ${CMAKE_CXX_COMPILER_ID}")
      set(morph_python_tests OFF)
    endif()
  endif()
  file(GLOB morph_python_test_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(file IN LISTS morph_python_test_files)
    if(NOT morph_python_tests)
      break()
    endif()
    get_filename_component(stem ${file} NAME_WE)
    string(REGEX REPLACE "^test_" "" stem ${stem})
    add_test(NAME python.${stem}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider -rs ${file}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    # pytest exits 5 when it collects nothing: a module that skips as a whole
    # (no shared data, a sanitizer build) is a skip for ctest too.
    # test_device.py evaluates on a Vulkan device (device="gpu"): label gpu.
    set(label cpu)
    if(stem STREQUAL "device")
      set(label gpu)
    endif()
    set_tests_properties(python.${stem} PROPERTIES LABELS ${label} ENVIRONMENT "${morph_python_env}" TIMEOUT 300
                         SKIP_RETURN_CODE 5)
  endforeach()
  # The Blender add-on's headless test (python/blender/test_addon.py, through
  # run_test.sh; docs/python.md "Blender add-on"): Blender finds the module
  # through the add-on's preferences, so no PYTHONPATH. Without `blender` on
  # PATH (or MORPH_BLENDER) it skips (exit 77). Not in a sanitizer build: the
  # instrumented module would need the ASan runtime preloaded into Blender.
  if(morph_python_tests AND NOT MORPH_SANITIZE)
    add_test(NAME python.blender
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/blender/run_test.sh ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(python.blender PROPERTIES LABELS cpu TIMEOUT 300 SKIP_RETURN_CODE 77
                         ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
  endif()
endif()
