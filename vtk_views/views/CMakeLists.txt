# View pipelines built from core frames, offscreen rendering, the dashboard and the shared
# view support (colour maps, text atlases, snapshots), and the output conventions every
# module writes files by (output_target.h, signal_cleanup.h, vtk_messages.h). Public
# headers: include/gaitscope_views/.
file(GLOB GAITSCOPE_VIEWS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gaitscope_views STATIC ${GAITSCOPE_VIEWS_SOURCES})
target_include_directories(gaitscope_views PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
gaitscope_install_library(gaitscope_views NAME views FOLDER ${CMAKE_CURRENT_SOURCE_DIR}
                          EXPORT gaitscopeVtkTargets)
target_link_libraries(gaitscope_views PUBLIC gaitscope_io gaitscope_sweep ${VTK_LIBRARIES} Threads::Threads)
