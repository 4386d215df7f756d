# `gaitscope report` end to end: its numbers against check --json, its errors, the page in
# headless Chromium and the PDF through poppler (all need Xvfb for the pictures).
gaitscope_gtest(report_cli_test SOURCES report_cli_test.cpp report_browser_test.cpp
  LIBS gaitscope_views gaitscope_test_images)
target_include_directories(report_cli_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..) # report_support.h
target_compile_definitions(report_cli_test PRIVATE
  GAITSCOPE_PYTHON="/usr/bin/python3"
  GAITSCOPE_BROWSER_CHECK="${CMAKE_CURRENT_SOURCE_DIR}/browser_check.py")
add_dependencies(report_cli_test gaitscope)
vtk_module_autoinit(TARGETS report_cli_test MODULES ${VTK_LIBRARIES})
