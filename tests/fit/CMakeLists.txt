# gaitscope_fit in process: its keys, a short search and the before/after report.
gaitscope_gtest(fit_test SOURCES fit_test.cpp LIBS gaitscope_fit gaitscope_io)
