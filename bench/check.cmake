# `gaitscope check`'s marginal cost per frame (walk + streaming metrics, in process and as the
# built command end to end) against one bare WalkSimulator::advance(), in the same run.
# Run: bench/bench_check (see docs/performance.md, "check: streaming metrics").
add_executable(bench_check ${CMAKE_CURRENT_SOURCE_DIR}/check_bench.cpp)
target_link_libraries(bench_check PRIVATE gaitscope_io gaitscope_sweep benchmark::benchmark)
target_compile_definitions(bench_check PRIVATE GAITSCOPE_EXE="$<TARGET_FILE:gaitscope>")
set_target_properties(bench_check PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(bench_check gaitscope) # the end-to-end benchmark runs the command
