# The gaitscope executable, run as a user would (exit codes, messages, output files).
gaitscope_gtest(cli_test
  SOURCES cli_commands_test.cpp cli_errors_test.cpp cli_presets_test.cpp cli_keys_test.cpp
          cli_messages_test.cpp cli_output_test.cpp cli_realism_test.cpp
  LIBS gaitscope_io gaitscope_sweep nlohmann_json::nlohmann_json)
add_dependencies(cli_test gaitscope)
# fuzz_config's seeds and findings (tests/fuzz/), through the configuration library and the
# executable.
gaitscope_gtest(config_fuzz_test SOURCES config_fuzz_test.cpp LIBS gaitscope_io)
target_include_directories(config_fuzz_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/fuzz)
add_dependencies(config_fuzz_test gaitscope)
