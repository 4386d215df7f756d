# Interactive viewer: state without a window, the real window offscreen under Xvfb (keys and
# mouse through the interactor), and the view/render --animation command lines.
gaitscope_gtest(viewer_state_test SOURCES viewer_state_test.cpp LIBS gaitscope_views)
