# `gaitscope report` of the default walk end to end (wall time, target < 5 s) against
# `gaitscope check --json` of the same walk in the same run, and the page writer alone.
# Needs an X display: xvfb-run -a -s "-screen 0 1280x1024x24" bench/bench_report
add_executable(bench_report ${CMAKE_CURRENT_SOURCE_DIR}/report_bench.cpp)
target_link_libraries(bench_report PRIVATE gaitscope_report benchmark::benchmark)
target_compile_definitions(bench_report PRIVATE GAITSCOPE_EXE="$<TARGET_FILE:gaitscope>")
set_target_properties(bench_report PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(bench_report gaitscope) # the end-to-end benchmark runs the command
