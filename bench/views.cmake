# Dashboard per-frame update + render vs a bare VTK scene with the same spheres and tubes.
# Needs an X display: xvfb-run -a -s "-screen 0 1280x1024x24" bench/bench_views (or scripts/bench)
add_executable(bench_views views_bench.cpp)
target_link_libraries(bench_views PRIVATE gaitscope_views gaitscope_io gaitscope_sweep benchmark::benchmark)
vtk_module_autoinit(TARGETS bench_views MODULES ${VTK_LIBRARIES})
