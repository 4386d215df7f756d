# gaitscope_analysis: metrics (against an independent reference), events, realism, check.
gaitscope_gtest(analysis_metrics_csv_test SOURCES analysis_metrics_csv_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/walk_support.cpp LIBS gaitscope_io)
gaitscope_gtest(analysis_normative_test SOURCES analysis_normative_test.cpp LIBS gaitscope_io)
gaitscope_gtest(analysis_gait_events_test SOURCES analysis_gait_events_test.cpp LIBS gaitscope_analysis)
gaitscope_gtest(analysis_realism_test SOURCES analysis_realism_test.cpp LIBS gaitscope_io)
# Compares with `gaitscope simulate --csv`, so it needs the executable.
gaitscope_gtest(analysis_realism_csv_test SOURCES analysis_realism_csv_test.cpp LIBS gaitscope_io)
add_dependencies(analysis_realism_csv_test gaitscope)
gaitscope_gtest(analysis_metrics_stream_test SOURCES analysis_metrics_stream_test.cpp analysis_metrics_reference.cpp ${PROJECT_SOURCE_DIR}/tests/support/walk_support.cpp LIBS gaitscope_io nlohmann_json::nlohmann_json)
gaitscope_gtest(analysis_metric_table_test SOURCES analysis_metric_table_test.cpp LIBS gaitscope_io)
gaitscope_gtest(analysis_check_realism_test SOURCES analysis_check_realism_test.cpp LIBS gaitscope_io)
# A walking model that is not the seed, through check, the metrics and the gait events.
gaitscope_gtest(analysis_variant_test SOURCES analysis_variant_test.cpp LIBS gaitscope_analysis gaitscope_test_variant)
