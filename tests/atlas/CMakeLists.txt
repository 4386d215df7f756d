# gaitscope atlas: writeAtlas in process (every file read back with VTK's readers and
# compared with the core's cells, bytes independent of the threads, atomic folder, readAtlas)
# the command line (cells vs `check --json`, bad sweeps, MPI ranks, signals, progress) and,
# when ParaView's Python is available, open_in_paraview.py.
gaitscope_gtest(atlas_test
  SOURCES atlas_write_test.cpp atlas_cli_test.cpp atlas_paraview_test.cpp atlas_test_support.cpp
          atlas_vti_stream_test.cpp atlas_resume_test.cpp atlas_keys_test.cpp
  LIBS gaitscope_atlas nlohmann_json::nlohmann_json)
# The streamed VTK files are tested against VTK's writers through their private header.
target_include_directories(atlas_test PRIVATE ${PROJECT_SOURCE_DIR}/vtk_views/atlas/src)
# The tests that run `mpirun`: their own executable and label (scripts/test-sanitized).
gaitscope_gtest(atlas_mpi_test
  SOURCES atlas_mpi_test.cpp atlas_test_support.cpp
  LIBS gaitscope_atlas
  LABELS mpi)
foreach(test IN ITEMS atlas_test atlas_mpi_test)
  target_compile_definitions(${test} PRIVATE GAITSCOPE_WITH_MPI=$<BOOL:${GAITSCOPE_WITH_MPI}>)
  add_dependencies(${test} gaitscope)
  vtk_module_autoinit(TARGETS ${test} MODULES ${VTK_LIBRARIES})
endforeach()
