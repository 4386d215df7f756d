# VTK views: pipeline facts without pixels, image regression (needs Xvfb), render CLI.
gaitscope_gtest(views_pipeline_test SOURCES views_pipeline_test.cpp views_frame_choice_test.cpp
  views_atlas_test.cpp views_registry_test.cpp LIBS gaitscope_views)
gaitscope_gtest(views_image_test SOURCES views_image_test.cpp LIBS gaitscope_views gaitscope_test_images)
gaitscope_gtest(views_render_cli_test SOURCES views_render_cli_test.cpp LIBS gaitscope_views)
add_dependencies(views_render_cli_test gaitscope)
vtk_module_autoinit(TARGETS views_pipeline_test views_image_test views_render_cli_test
                    MODULES ${VTK_LIBRARIES})
# Output conventions (output files and folders, signal clean-up, VTK messages): no display.
gaitscope_gtest(views_output_test SOURCES views_output_test.cpp LIBS gaitscope_views)
vtk_module_autoinit(TARGETS views_output_test MODULES ${VTK_LIBRARIES})
# White-box: the glyph-atlas text is private to the views library.
gaitscope_gtest(views_text_test SOURCES views_text_test.cpp LIBS gaitscope_views gaitscope_test_images)
target_include_directories(views_text_test PRIVATE ${PROJECT_SOURCE_DIR}/vtk_views/views/src)
vtk_module_autoinit(TARGETS views_text_test MODULES ${VTK_LIBRARIES})
# The chart's normative mode: pipeline facts and its image (needs Xvfb).
gaitscope_gtest(views_normative_test SOURCES views_normative_test.cpp views_normative_layout_test.cpp
  LIBS gaitscope_views gaitscope_test_images)
vtk_module_autoinit(TARGETS views_normative_test MODULES ${VTK_LIBRARIES})
gaitscope_gtest(views_normative_cli_test SOURCES views_normative_cli_test.cpp LIBS gaitscope_views gaitscope_test_images)
add_dependencies(views_normative_cli_test gaitscope)
vtk_module_autoinit(TARGETS views_normative_cli_test MODULES ${VTK_LIBRARIES})
gaitscope_gtest(views_layout_test SOURCES views_layout_test.cpp views_atlas_layout_test.cpp
  LIBS gaitscope_views)
vtk_module_autoinit(TARGETS views_layout_test MODULES ${VTK_LIBRARIES})
gaitscope_gtest(views_ellipse_test SOURCES views_ellipse_test.cpp LIBS gaitscope_views gaitscope_test_images)
vtk_module_autoinit(TARGETS views_ellipse_test MODULES ${VTK_LIBRARIES})
# A walking model that is not the seed: the chart's phase bands and the dashboard's header.
gaitscope_gtest(views_variant_test SOURCES views_variant_test.cpp LIBS gaitscope_views gaitscope_test_variant)
vtk_module_autoinit(TARGETS views_variant_test MODULES ${VTK_LIBRARIES})
