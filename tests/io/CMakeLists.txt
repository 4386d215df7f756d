# gaitscope_io: the configuration reading: fuzz_config's seeds and findings (tests/fuzz/),
# through the library and the executable.
gaitscope_gtest(io_config_fuzz_test SOURCES io_config_fuzz_test.cpp LIBS gaitscope_io)
target_include_directories(io_config_fuzz_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/fuzz)
add_dependencies(io_config_fuzz_test gaitscope)
