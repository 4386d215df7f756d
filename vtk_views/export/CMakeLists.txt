# The ParaView/OpenSim/CSV writers. Public header: include/gaitscope_export/export.h. Depends
# on core, VTK's writers and views' public output_target.h (the atomic output folder), never
# on the viewer.
file(GLOB GAITSCOPE_EXPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gaitscope_export STATIC ${GAITSCOPE_EXPORT_SOURCES})
target_include_directories(gaitscope_export PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
gaitscope_install_library(gaitscope_export NAME export FOLDER ${CMAKE_CURRENT_SOURCE_DIR}
                          EXPORT gaitscopeVtkTargets)
target_link_libraries(gaitscope_export PUBLIC gaitscope_views ${VTK_LIBRARIES})
