# Interactive viewer: state without a window, the real window offscreen under Xvfb (keys and
# mouse through the interactor), and the view/render --animation command lines.
gaitscope_gtest(viewer_state_test SOURCES viewer_state_test.cpp LIBS gaitscope_viewer)
gaitscope_gtest(viewer_keys_test SOURCES viewer_keys_test.cpp LIBS gaitscope_viewer)
gaitscope_gtest(viewer_endless_test SOURCES viewer_endless_test.cpp LIBS gaitscope_viewer)
gaitscope_gtest(viewer_window_test SOURCES viewer_window_test.cpp viewer_atlas_test.cpp
                viewer_layout_test.cpp
                LIBS gaitscope_viewer gaitscope_test_images)
vtk_module_autoinit(TARGETS viewer_window_test MODULES ${VTK_LIBRARIES})
gaitscope_gtest(viewer_window_endless_test SOURCES viewer_window_endless_test.cpp
                LIBS gaitscope_viewer)
vtk_module_autoinit(TARGETS viewer_window_endless_test MODULES ${VTK_LIBRARIES})
gaitscope_gtest(viewer_cli_test SOURCES viewer_cli_test.cpp LIBS gaitscope_views)
add_dependencies(viewer_cli_test gaitscope)
vtk_module_autoinit(TARGETS viewer_cli_test MODULES ${VTK_LIBRARIES})
gaitscope_gtest(viewer_normative_test SOURCES viewer_normative_test.cpp LIBS gaitscope_viewer)
vtk_module_autoinit(TARGETS viewer_normative_test MODULES ${VTK_LIBRARIES})
# A walking model that is not the seed: the timeline's window, growth and reversals.
gaitscope_gtest(viewer_variant_test SOURCES viewer_variant_test.cpp LIBS gaitscope_viewer gaitscope_test_variant)
