# gaitscope_report: the page from the library (no display, no VTK: also in a build without
# VTK). `gaitscope report` end to end is in cli/ (a build with VTK only).
gaitscope_gtest(report_page_test SOURCES report_page_test.cpp LIBS gaitscope_report)
