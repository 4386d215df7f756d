# Dashboard per-frame update + render vs a bare VTK scene with the same spheres and tubes.
# Needs an X display: xvfb-run -a -s "-screen 0 1280x1024x24" bench/views_bench
add_executable(views_bench views_bench.cpp)
target_link_libraries(views_bench PRIVATE gaitscope_views gaitscope_core benchmark::benchmark)
vtk_module_autoinit(TARGETS views_bench MODULES ${VTK_LIBRARIES})
