# Run by ctest before the tests of a sanitizer build (MORPH_SANITIZE; added as
# a TEST_INCLUDE_FILES entry by the top-level CMakeLists.txt). Options already
# in the environment come after ours, so they win.
set(morph_sanitizer_dir "${CMAKE_CURRENT_LIST_DIR}")
foreach(pair
    "ASAN_OPTIONS=detect_leaks=1:detect_stack_use_after_return=1:check_initialization_order=1:strict_string_checks=1"
    "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1"
    "LSAN_OPTIONS=suppressions=${morph_sanitizer_dir}/lsan.supp:print_suppressions=0")
  string(FIND "${pair}" "=" eq)
  string(SUBSTRING "${pair}" 0 ${eq} name)
  math(EXPR eq "${eq} + 1")
  string(SUBSTRING "${pair}" ${eq} -1 value)
  if(DEFINED ENV{${name}} AND NOT "$ENV{${name}}" STREQUAL "")
    set(value "${value}:$ENV{${name}}")
  endif()
  set(ENV{${name}} "${value}")
endforeach()
