# gaitscope_solver: kinematics (every Jacobian against finite differences), the walk, its
# validation and its invariants.
gaitscope_gtest(solver_kinematics_test SOURCES solver_kinematics_test.cpp LIBS gaitscope_solver)
gaitscope_gtest(solver_walk_test SOURCES solver_walk_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/walk_support.cpp LIBS gaitscope_analysis)
gaitscope_gtest(solver_validation_test SOURCES solver_validation_test.cpp LIBS gaitscope_solver)
gaitscope_gtest(solver_trig_test SOURCES solver_trig_test.cpp LIBS gaitscope_solver)
target_include_directories(solver_trig_test PRIVATE ${PROJECT_SOURCE_DIR}/core/solver/src)
gaitscope_gtest(solver_long_walk_test SOURCES solver_long_walk_test.cpp LIBS gaitscope_analysis)
gaitscope_gtest(solver_velocity_ellipse_test SOURCES solver_velocity_ellipse_test.cpp LIBS gaitscope_solver)
gaitscope_gtest(solver_frame_columns_test SOURCES solver_frame_columns_test.cpp LIBS gaitscope_solver)
