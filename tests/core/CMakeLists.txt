gaitscope_gtest(core_kinematics_test SOURCES core_kinematics_test.cpp LIBS gaitscope_core)
gaitscope_gtest(core_walk_test SOURCES core_walk_test.cpp core_test_support.cpp LIBS gaitscope_core)
gaitscope_gtest(core_validation_test SOURCES core_validation_test.cpp LIBS gaitscope_core)
gaitscope_gtest(core_metrics_csv_test SOURCES core_metrics_csv_test.cpp core_test_support.cpp LIBS gaitscope_core)
gaitscope_gtest(core_trig_test SOURCES core_trig_test.cpp LIBS gaitscope_core)
target_include_directories(core_trig_test PRIVATE ${PROJECT_SOURCE_DIR}/core/src) # white-box
