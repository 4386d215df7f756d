# gaitscope_io: the configuration reading: fuzz_config's seeds and findings (tests/fuzz/),
# through the library and the executable.
gaitscope_gtest(io_config_fuzz_test SOURCES io_config_fuzz_test.cpp LIBS gaitscope_io)
target_include_directories(io_config_fuzz_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/fuzz)
add_dependencies(io_config_fuzz_test gaitscope)
# The CSV and the docs against the frame-column table.
gaitscope_gtest(io_frame_columns_test SOURCES io_frame_columns_test.cpp LIBS gaitscope_io)
# check's table and JSON in process, against the metric table.
gaitscope_gtest(io_check_report_test SOURCES io_check_report_test.cpp LIBS gaitscope_io)
# io's messages in its own terms (override labels, output remedies).
gaitscope_gtest(io_messages_test SOURCES io_messages_test.cpp LIBS gaitscope_io)
