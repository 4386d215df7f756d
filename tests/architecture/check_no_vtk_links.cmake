# Fails when one of the programs links VTK, directly or through another library: the test
# programs of the layers without VTK (and, in a build with GAITSCOPE_WITH_VTK=OFF, the
# gaitscope executable) must run where VTK is not installed. Reads `ldd` (every shared
# library the loader would map, transitively).
# Usage: cmake -DPROGRAMS=<file>|<file>... -P check_no_vtk_links.cmake
if(NOT PROGRAMS)
  message(FATAL_ERROR "check_no_vtk_links.cmake: pass -DPROGRAMS=<executables, |-separated>")
endif()
string(REPLACE "|" ";" PROGRAMS "${PROGRAMS}")
find_program(LDD ldd REQUIRED)
set(violations "")
foreach(program IN LISTS PROGRAMS)
  if(NOT EXISTS "${program}")
    message(FATAL_ERROR "check_no_vtk_links.cmake: ${program} does not exist (build it first)")
  endif()
  execute_process(COMMAND ${LDD} "${program}" OUTPUT_VARIABLE libraries
                  ERROR_VARIABLE error RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "check_no_vtk_links.cmake: ldd ${program} failed: ${error}")
  endif()
  string(REGEX MATCHALL "libvtk[^ \t\n]*" vtk "${libraries}")
  if(vtk)
    list(REMOVE_DUPLICATES vtk)
    list(LENGTH vtk count)
    list(GET vtk 0 first)
    get_filename_component(name "${program}" NAME)
    string(APPEND violations "  ${name} links VTK (${count} libraries, e.g. ${first})\n")
  endif()
endforeach()
if(violations)
  message(FATAL_ERROR "programs that must not link VTK do:\n${violations}")
endif()
list(LENGTH PROGRAMS count)
message(STATUS "no VTK linked by any of ${count} programs")
