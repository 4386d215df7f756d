# The module graph (docs/architecture.md): no source includes across a forbidden edge.
add_test(NAME architecture_includes
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake)
# The check itself must catch each kind of violation (a fixture tree with one of each).
add_test(NAME architecture_includes_detects_violations
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/fixture -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake)
set_tests_properties(architecture_includes_detects_violations PROPERTIES
  PASS_REGULAR_EXPRESSION
  "core/solver/src/uses_vtk.cpp.*core/io/src/uses_cli.cpp.*core/params/src/uses_solver.cpp.*core/analysis/src/uses_io.cpp.*core/io/src/uses_report.cpp.*core/report/src/uses_fit.cpp.*vtk_views/views/src/uses_export.cpp.*vtk_views/export/src/uses_viewer.cpp.*vtk_views/atlas/src/uses_viewer.cpp")

# The test programs of the layers without VTK (tests/CMakeLists.txt lists them) link no VTK
# library, nor does the executable of a build without VTK. The check must catch one that does:
# the executable of a build with VTK.
set(_no_vtk_programs)
foreach(test IN LISTS GAITSCOPE_TESTS_WITHOUT_VTK)
  list(APPEND _no_vtk_programs $<TARGET_FILE:${test}>)
endforeach()
if(NOT GAITSCOPE_WITH_VTK)
  list(APPEND _no_vtk_programs $<TARGET_FILE:gaitscope>)
endif()
list(JOIN _no_vtk_programs "|" _no_vtk_programs) # add_test would split a ;-list
add_test(NAME architecture_no_vtk_links
         COMMAND ${CMAKE_COMMAND} "-DPROGRAMS=${_no_vtk_programs}" -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/check_no_vtk_links.cmake)
if(GAITSCOPE_WITH_VTK)
  add_test(NAME architecture_no_vtk_links_detects_vtk
           COMMAND ${CMAKE_COMMAND} "-DPROGRAMS=$<TARGET_FILE:gaitscope>" -P
                   ${CMAKE_CURRENT_SOURCE_DIR}/check_no_vtk_links.cmake)
  set_tests_properties(architecture_no_vtk_links_detects_vtk PROPERTIES
    PASS_REGULAR_EXPRESSION "gaitscope links VTK \\([0-9]+ libraries, e\\.g\\. libvtk")
endif()

# The model variant is a seam: no code outside core/solver/variants/ compares a phase number.
add_test(NAME architecture_phase_numbers
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/check_phase_numbers.cmake)
# The check catches each kind of comparison on the fixture tree, and leaves a variant's own.
add_test(NAME architecture_phase_numbers_detects_violations
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/fixture -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/check_phase_numbers.cmake)
set_tests_properties(architecture_phase_numbers_detects_violations PROPERTIES
  PASS_REGULAR_EXPRESSION
  "counts_cycles.cpp: bool endsCycle.*counts_cycles.cpp: bool lands.*walks.cpp: bool walking.*walks.cpp: switch.*walks.cpp: return previousState"
  FAIL_REGULAR_EXPRESSION "example_states")
