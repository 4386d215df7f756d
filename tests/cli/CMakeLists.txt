# The gaitscope executable, run as a user would (exit codes, messages, output files).
gaitscope_gtest(cli_test
  SOURCES cli_commands_test.cpp cli_errors_test.cpp cli_presets_test.cpp cli_keys_test.cpp
          cli_messages_test.cpp cli_output_test.cpp cli_realism_test.cpp
  LIBS gaitscope_io gaitscope_sweep gaitscope_fit nlohmann_json::nlohmann_json)
add_dependencies(cli_test gaitscope)
