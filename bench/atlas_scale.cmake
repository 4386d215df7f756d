# The atlas at cluster scale (issue 21): 1, 2 and 4 MPI ranks on a sweep whose dear cells lie
# in one corner, and the resident memory at 10^6 and 4 x 10^6 cells. Runs the built command
# (and mpirun). Run: bench/bench_atlas_scale (docs/performance.md, "Atlas at scale").
add_executable(bench_atlas_scale ${CMAKE_CURRENT_SOURCE_DIR}/atlas_scale_bench.cpp)
target_link_libraries(bench_atlas_scale PRIVATE benchmark::benchmark)
target_compile_definitions(bench_atlas_scale PRIVATE GAITSCOPE_EXE="$<TARGET_FILE:gaitscope>")
set_target_properties(bench_atlas_scale PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(bench_atlas_scale gaitscope)
