# The parameter atlas (issue 11): one cell against the solver alone for the same frames, a
# 100 x 100 atlas of the default walk on 1 and 2 threads (in process and as the built
# command), interleaved in the same run. Run: bench/bench_atlas (docs/performance.md).
add_executable(bench_atlas ${CMAKE_CURRENT_SOURCE_DIR}/atlas_bench.cpp)
target_link_libraries(bench_atlas PRIVATE gaitscope_atlas gaitscope_io gaitscope_sweep benchmark::benchmark)
target_compile_definitions(bench_atlas PRIVATE GAITSCOPE_EXE="$<TARGET_FILE:gaitscope>")
set_target_properties(bench_atlas PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(bench_atlas gaitscope) # the end-to-end benchmark runs the command
vtk_module_autoinit(TARGETS bench_atlas MODULES ${VTK_LIBRARIES})
