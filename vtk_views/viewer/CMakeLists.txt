# The interactive inspector: viewer state, timeline, window, controls, picking, animation
# output. Public headers: include/gaitscope_viewer/. Depends on views.
file(GLOB GAITSCOPE_VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gaitscope_viewer STATIC ${GAITSCOPE_VIEWER_SOURCES})
target_include_directories(gaitscope_viewer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
gaitscope_install_library(gaitscope_viewer NAME viewer FOLDER ${CMAKE_CURRENT_SOURCE_DIR}
                          EXPORT gaitscopeVtkTargets)
target_link_libraries(gaitscope_viewer PUBLIC gaitscope_views ${VTK_LIBRARIES})
