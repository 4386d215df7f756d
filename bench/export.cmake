# Export throughput (frames/s) against a bare vtkXMLPolyDataWriter loop on the same
# polydata in the same run, and the peak memory of 1 000- vs 100 000-frame exports
# (measured in a child process). Run: bench/bench_export (see docs/performance.md).
add_executable(bench_export ${CMAKE_CURRENT_SOURCE_DIR}/export_bench.cpp)
target_include_directories(bench_export PRIVATE ${PROJECT_SOURCE_DIR}/vtk_views/export/src)
target_link_libraries(bench_export PRIVATE gaitscope_export gaitscope_io gaitscope_sweep benchmark::benchmark)
set_target_properties(bench_export PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
vtk_module_autoinit(TARGETS bench_export MODULES ${VTK_LIBRARIES})
