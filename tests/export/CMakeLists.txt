# gaitscope export: round trip of every file with VTK's readers, CSV/.mot agreement, the
# CLI's atomic folder and errors, and (when ParaView's Python is available) the script.
gaitscope_gtest(export_test
  SOURCES export_roundtrip_test.cpp export_tables_test.cpp export_cli_test.cpp
          export_paraview_test.cpp export_every_test.cpp export_realism_test.cpp
          export_test_support.cpp
  LIBS gaitscope_export)
add_dependencies(export_test gaitscope)
vtk_module_autoinit(TARGETS export_test MODULES ${VTK_LIBRARIES})
