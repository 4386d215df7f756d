# GAITSCOPE_SANITIZE: a comma-separated list of sanitizers (e.g. "address,undefined") that
# every target in the tree is compiled and linked with. Used by scripts/test for its second,
# sanitized run of the whole suite (docs/ci.md). A report is an error: UBSan does not recover,
# and scripts/test sets ASAN_OPTIONS/UBSAN_OPTIONS/LSAN_OPTIONS (tests/sanitizers/).
set(GAITSCOPE_SANITIZE "" CACHE STRING
    "Sanitizers to build everything with, e.g. address,undefined (empty: none)")

set(_gaitscope_sanitizers "${GAITSCOPE_SANITIZE}")
if(GAITSCOPE_FUZZ AND NOT _gaitscope_sanitizers)
  # A fuzz tree looks for memory errors and undefined behaviour too (cmake/fuzz.cmake).
  set(_gaitscope_sanitizers address,undefined)
endif()
if(_gaitscope_sanitizers)
  string(REPLACE " " "" _gaitscope_sanitizers "${_gaitscope_sanitizers}")
  string(REPLACE "," ";" _gaitscope_sanitizer_list "${_gaitscope_sanitizers}")
  foreach(s IN LISTS _gaitscope_sanitizer_list)
    if(NOT s MATCHES "^(address|undefined|leak|thread|memory)$")
      message(FATAL_ERROR "GAITSCOPE_SANITIZE: unknown sanitizer '${s}' "
                          "(allowed: address, undefined, leak, thread, memory, comma-separated)")
    endif()
  endforeach()
  set(_gaitscope_sanitize_flags -fsanitize=${_gaitscope_sanitizers} -fno-omit-frame-pointer)
  if("undefined" IN_LIST _gaitscope_sanitizer_list)
    # A UBSan report aborts the process, so the test that triggers it fails.
    list(APPEND _gaitscope_sanitize_flags -fno-sanitize-recover=all)
  endif()
  add_compile_options(${_gaitscope_sanitize_flags})
  add_link_options(${_gaitscope_sanitize_flags})
  if("address" IN_LIST _gaitscope_sanitizer_list OR "leak" IN_LIST _gaitscope_sanitizer_list)
    # Libraries stay loaded until exit so the leak check sees them (see the source); linked
    # into every executable by gaitscope_sanitize_executables() at the end of the top level.
    add_library(gaitscope_no_dlclose OBJECT ${PROJECT_SOURCE_DIR}/tests/sanitizers/no_dlclose.cpp)
  endif()
  message(STATUS "gaitscope: building with -fsanitize=${_gaitscope_sanitizers}")
endif()

# Links gaitscope_no_dlclose into every executable defined in `dir` and below.
function(gaitscope_sanitize_executables dir)
  if(NOT TARGET gaitscope_no_dlclose)
    return()
  endif()
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    if(type STREQUAL "EXECUTABLE")
      target_link_libraries(${target} PRIVATE gaitscope_no_dlclose)
    endif()
  endforeach()
  get_property(subdirectories DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(subdirectory IN LISTS subdirectories)
    gaitscope_sanitize_executables(${subdirectory})
  endforeach()
endfunction()
