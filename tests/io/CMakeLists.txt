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
# Finding the installed data from the executable's place (the layout as CMake has it).
gaitscope_gtest(io_data_paths_test SOURCES io_data_paths_test.cpp LIBS gaitscope_io)
target_compile_definitions(io_data_paths_test PRIVATE
  GAITSCOPE_TEST_INSTALL_BINDIR="${CMAKE_INSTALL_BINDIR}"
  GAITSCOPE_TEST_INSTALL_DATA_SUBDIR="${CMAKE_INSTALL_DATADIR}/gaitscope")
# The Python literals of the generated ParaView scripts, read back by Python.
gaitscope_gtest(io_paraview_script_test SOURCES io_paraview_script_test.cpp LIBS gaitscope_io)
