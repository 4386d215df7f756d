# The parameter atlas: every cell of a sweep evaluated as `check` does, on every core
# (oneTBB) and every MPI rank (VTK's vtkMPIController), written as CSV, VTK image data and
# a parallel .pvti. Public headers: include/gaitscope_atlas/. Depends on core and the views'
# public headers (the atomic output folder, gaitscope_views/output_target.h); never on the
# viewer or export.
find_package(TBB REQUIRED)
# MPI is optional: on by default when VTK's ParallelMPI module (Debian's VTK has it) and an
# MPI implementation are found. A build without it still makes atlases in one process.
find_package(VTK 9.1 QUIET COMPONENTS ParallelMPI)
set(GAITSCOPE_MPI_FOUND OFF)
if(TARGET VTK::ParallelMPI)
  set(GAITSCOPE_MPI_FOUND ON)
endif()
option(GAITSCOPE_WITH_MPI "Split atlases over MPI ranks (mpirun -np K gaitscope atlas ...)"
       ${GAITSCOPE_MPI_FOUND})
if(GAITSCOPE_WITH_MPI AND NOT GAITSCOPE_MPI_FOUND)
  message(FATAL_ERROR "GAITSCOPE_WITH_MPI is ON but VTK's ParallelMPI module was not found")
endif()
message(STATUS "gaitscope atlas: MPI ${GAITSCOPE_WITH_MPI}")

file(GLOB GAITSCOPE_ATLAS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gaitscope_atlas STATIC ${GAITSCOPE_ATLAS_SOURCES})
target_include_directories(gaitscope_atlas PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
gaitscope_install_library(gaitscope_atlas NAME atlas FOLDER ${CMAKE_CURRENT_SOURCE_DIR}
                          EXPORT gaitscopeVtkTargets)
target_link_libraries(gaitscope_atlas PUBLIC gaitscope_sweep gaitscope_views
                                             VTK::CommonCore VTK::CommonDataModel VTK::IOXML
                                             VTK::IOParallelXML VTK::ParallelCore
                                      PRIVATE TBB::tbb)
if(GAITSCOPE_WITH_MPI)
  target_link_libraries(gaitscope_atlas PRIVATE VTK::ParallelMPI)
  target_compile_definitions(gaitscope_atlas PRIVATE GAITSCOPE_WITH_MPI=1)
else()
  target_compile_definitions(gaitscope_atlas PRIVATE GAITSCOPE_WITH_MPI=0)
endif()
