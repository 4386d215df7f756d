# `gaitscope fit` from the default configuration: the built command end to end (evaluations,
# wall and CPU time against the 30 s target) and one evaluation in process.
# Run: bench/bench_fit (see docs/performance.md, "fit").
add_executable(bench_fit ${CMAKE_CURRENT_SOURCE_DIR}/fit_bench.cpp)
target_link_libraries(bench_fit PRIVATE gaitscope_io gaitscope_sweep benchmark::benchmark)
target_compile_definitions(bench_fit PRIVATE GAITSCOPE_EXE="$<TARGET_FILE:gaitscope>")
set_target_properties(bench_fit PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(bench_fit gaitscope) # the end-to-end benchmark runs the command
