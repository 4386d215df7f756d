# The Python module's pytest files, one CTest test each, run with the Python the module is
# built for (Debian's /usr/bin/python3) on the build tree's package (build/python).
set(python_test_environment
  "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
  "GAITSCOPE_EXE=$<TARGET_FILE:gaitscope>"
  "GAITSCOPE_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "GAITSCOPE_PYTHON_OUT=${PROJECT_BINARY_DIR}/tests/python/out"
  "MPLBACKEND=Agg")
file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
# A build without VTK has no _render (nor the atlas command): its render, export, ParaView and
# atlas-command tests are not run, and
# test_no_render checks the message render and export give there instead.
set(python_tests_needing_vtk test_render test_paraview)
foreach(test_file IN LISTS python_tests)
  get_filename_component(name ${test_file} NAME_WE)
  set(pytest_filter)
  if(GAITSCOPE_WITH_VTK)
    if(name STREQUAL "test_no_render")
      continue()
    endif()
  else()
    if(name IN_LIST python_tests_needing_vtk)
      continue()
    endif()
    # No export, and no `gaitscope atlas` to compare the Python atlas with.
    set(pytest_filter -k "not export and not atlas_matches_atlas_csv")
  endif()
  add_test(NAME python_${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider -rs ${pytest_filter}
                   ${test_file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python_${name} PROPERTIES ENVIRONMENT "${python_test_environment}"
                       TIMEOUT 600 LABELS python)
endforeach()
