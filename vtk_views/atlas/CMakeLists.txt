# The parameter atlas's files: the cells are computed by gaitscope_sweep (threads, MPI,
# records, resume); this writes them as CSV (the sweep's), VTK image data (.vti, a parallel
# .pvti with its pieces, or for 4 to 6 keys a .pvd collection of 3-D blocks) streamed from
# the records, and reads them back. Public headers: include/gaitscope_atlas/. Depends on
# core and the views' public headers; never on the viewer or export.
find_package(TBB REQUIRED)
file(GLOB GAITSCOPE_ATLAS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gaitscope_atlas STATIC ${GAITSCOPE_ATLAS_SOURCES})
target_include_directories(gaitscope_atlas PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
gaitscope_install_library(gaitscope_atlas NAME atlas FOLDER ${CMAKE_CURRENT_SOURCE_DIR}
                          EXPORT gaitscopeVtkTargets)
target_link_libraries(gaitscope_atlas PUBLIC gaitscope_sweep gaitscope_io gaitscope_views
                                             VTK::CommonCore VTK::CommonDataModel VTK::IOXML
                                             VTK::IOCore VTK::CommonExecutionModel
                                      PRIVATE TBB::tbb VTK::zlib)
