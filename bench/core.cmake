# Core solver benchmarks: our IK step, one walk frame and one gait cycle against one
# KDL ChainIkSolverVel_pinv step on the same 2-link chain (the speed target's baseline).
find_package(orocos_kdl REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE) # KDL's public headers include Eigen

# orocos_kdl 1.5 exports only variables (no imported target).
add_executable(bench_core ${CMAKE_CURRENT_SOURCE_DIR}/core_bench.cpp)
target_include_directories(bench_core SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(bench_core PRIVATE gaitscope_io gaitscope_sweep benchmark::benchmark
                                         ${orocos_kdl_LIBRARIES} Eigen3::Eigen)
set_target_properties(bench_core PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
