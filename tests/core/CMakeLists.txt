gaitscope_gtest(core_kinematics_test SOURCES core_kinematics_test.cpp LIBS gaitscope_core)
gaitscope_gtest(core_walk_test SOURCES core_walk_test.cpp core_test_support.cpp LIBS gaitscope_core)
gaitscope_gtest(core_validation_test SOURCES core_validation_test.cpp LIBS gaitscope_core)
gaitscope_gtest(core_metrics_csv_test SOURCES core_metrics_csv_test.cpp core_test_support.cpp LIBS gaitscope_core)
gaitscope_gtest(core_trig_test SOURCES core_trig_test.cpp LIBS gaitscope_core)
target_include_directories(core_trig_test PRIVATE ${PROJECT_SOURCE_DIR}/core/src) # white-box
gaitscope_gtest(core_normative_test SOURCES core_normative_test.cpp LIBS gaitscope_core)
gaitscope_gtest(core_gait_events_test SOURCES core_gait_events_test.cpp LIBS gaitscope_core)
gaitscope_gtest(core_realism_test SOURCES core_realism_test.cpp LIBS gaitscope_core)
# Compares with `gaitscope simulate --csv`, so it needs the executable.
gaitscope_gtest(core_realism_csv_test SOURCES core_realism_csv_test.cpp LIBS gaitscope_core)
add_dependencies(core_realism_csv_test gaitscope)
