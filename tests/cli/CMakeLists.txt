# The gaitscope executable, run as a user would (exit codes, messages, output files): the
# commands of every build, and (cli_vtk_test) the messages of the commands that need VTK.
gaitscope_gtest(cli_test
  SOURCES cli_commands_test.cpp cli_errors_test.cpp cli_presets_test.cpp cli_keys_test.cpp
          cli_messages_test.cpp cli_output_test.cpp cli_realism_test.cpp cli_extended_test.cpp
          cli_extended_targets_test.cpp
  LIBS gaitscope_io gaitscope_sweep gaitscope_fit nlohmann_json::nlohmann_json)
add_dependencies(cli_test gaitscope)
# A build without VTK expects the commands that need it to say so.
target_compile_definitions(cli_test PRIVATE GAITSCOPE_WITH_VTK=$<BOOL:${GAITSCOPE_WITH_VTK}>)
if(GAITSCOPE_WITH_VTK)
  gaitscope_gtest(cli_vtk_test SOURCES cli_vtk_messages_test.cpp LIBS gaitscope_io)
  add_dependencies(cli_vtk_test gaitscope)
endif()
