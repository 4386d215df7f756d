# gaitscope_solver: kinematics (every Jacobian against finite differences), the walk, its
# validation and its invariants.
gaitscope_gtest(solver_kinematics_test SOURCES solver_kinematics_test.cpp LIBS gaitscope_solver)
gaitscope_gtest(solver_walk_test SOURCES solver_walk_test.cpp solver_every_model_test.cpp
                ${PROJECT_SOURCE_DIR}/tests/support/walk_support.cpp LIBS gaitscope_analysis)
gaitscope_gtest(solver_validation_test SOURCES solver_validation_test.cpp LIBS gaitscope_solver)
gaitscope_gtest(solver_trig_test SOURCES solver_trig_test.cpp LIBS gaitscope_solver)
target_include_directories(solver_trig_test PRIVATE ${PROJECT_SOURCE_DIR}/core/solver/src)
gaitscope_gtest(solver_long_walk_test SOURCES solver_long_walk_test.cpp LIBS gaitscope_analysis)
gaitscope_gtest(solver_velocity_ellipse_test SOURCES solver_velocity_ellipse_test.cpp LIBS gaitscope_solver)
# A walking model for tests only (test_variant/), not registered for users: the tests of the
# analysis, the views and the viewer run it to prove they know no phase of the seed.
add_library(gaitscope_test_variant STATIC test_variant/seven_phase_variant.cpp)
target_include_directories(gaitscope_test_variant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/test_variant)
target_link_libraries(gaitscope_test_variant PUBLIC gaitscope_solver)
gaitscope_gtest(solver_variant_test SOURCES solver_variant_test.cpp LIBS gaitscope_test_variant gaitscope_analysis)
gaitscope_gtest(solver_frame_columns_test SOURCES solver_frame_columns_test.cpp LIBS gaitscope_solver)
# The extended model (core/solver/variants/extended/): its walk's guarantees against the
# frames, its plan's constants, and its validation.
gaitscope_gtest(solver_extended_walk_test SOURCES solver_extended_walk_test.cpp LIBS gaitscope_analysis)
target_include_directories(solver_extended_walk_test PRIVATE ${PROJECT_SOURCE_DIR}/core/solver/src
                           ${PROJECT_SOURCE_DIR}/core/solver/variants/extended)
gaitscope_gtest(solver_extended_validation_test SOURCES solver_extended_validation_test.cpp LIBS gaitscope_solver)
