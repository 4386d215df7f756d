# gaitscope_sweep: the parameter atlas's grid, cells and table, and its computation: the
# cells on every core (oneTBB) and every MPI rank (MPI used directly), streamed to record
# files, resumable. No VTK.
find_package(TBB REQUIRED)
# MPI is optional: on by default when an MPI implementation is found. A build without it
# still makes atlases in one process.
find_package(MPI QUIET COMPONENTS C)
option(GAITSCOPE_WITH_MPI "Split atlases over MPI ranks (mpirun -np K gaitscope atlas ...)"
       ${MPI_C_FOUND})
if(GAITSCOPE_WITH_MPI AND NOT MPI_C_FOUND)
  message(FATAL_ERROR "GAITSCOPE_WITH_MPI is ON but no MPI implementation was found")
endif()
message(STATUS "gaitscope atlas: MPI ${GAITSCOPE_WITH_MPI}")

gaitscope_library(NAME sweep PUBLIC gaitscope_analysis PRIVATE TBB::tbb)
if(GAITSCOPE_WITH_MPI)
  target_link_libraries(gaitscope_sweep PRIVATE MPI::MPI_C)
  # The C API only: no MPI C++ bindings (removed from MPI 3, still in OpenMPI's mpi.h).
  target_compile_definitions(gaitscope_sweep PRIVATE GAITSCOPE_WITH_MPI=1 OMPI_SKIP_MPICXX=1
                                                     MPICH_SKIP_MPICXX=1)
else()
  target_compile_definitions(gaitscope_sweep PRIVATE GAITSCOPE_WITH_MPI=0)
endif()
