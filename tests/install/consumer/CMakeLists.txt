# A project outside gaitscope's tree that uses the installed package, as another project
# would (tests/install/install_test.cmake configures it against a temporary prefix).
#   -DCMAKE_PREFIX_PATH=<prefix>  -DGAITSCOPE_EXPECTED_VERSION=<x.y.z>  -DWITH_VTK=ON|OFF
cmake_minimum_required(VERSION 3.20)
# C as well: a gaitscope built with MPI needs MPI's C API (gaitscope::sweep).
project(gaitscope_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# The version file and the component list refuse what the package is not.
find_package(gaitscope 1000 QUIET)
if(gaitscope_FOUND)
  message(FATAL_ERROR "find_package(gaitscope 1000) accepted version ${gaitscope_VERSION}")
endif()
find_package(gaitscope QUIET COMPONENTS nonsense)
if(gaitscope_FOUND)
  message(FATAL_ERROR "find_package(gaitscope COMPONENTS nonsense) was accepted")
endif()

find_package(gaitscope ${GAITSCOPE_EXPECTED_VERSION} EXACT REQUIRED)
cmake_path(IS_PREFIX CMAKE_PREFIX_PATH "${gaitscope_DIR}" NORMALIZE _in_prefix)
if(NOT _in_prefix)
  message(FATAL_ERROR "gaitscope was found in ${gaitscope_DIR}, not in ${CMAKE_PREFIX_PATH}")
endif()
foreach(library params solver analysis sweep fit io report gaitscope)
  if(NOT TARGET gaitscope::${library})
    message(FATAL_ERROR "the package has no target gaitscope::${library}")
  endif()
endforeach()
message(STATUS "consumer: gaitscope ${gaitscope_VERSION} from ${gaitscope_DIR}, "
               "data in ${gaitscope_DATA_DIR}")

# One translation unit including every installed header of `folder`: each must compile
# with only what the package's targets give (no header of the source tree behind it).
function(include_every_header out)
  set(text "// Generated: every installed header of ${ARGN}.\n")
  foreach(folder IN LISTS ARGN)
    file(GLOB_RECURSE headers RELATIVE ${CMAKE_PREFIX_PATH}/include
         ${CMAKE_PREFIX_PATH}/include/${folder}/*.h)
    if(NOT headers)
      message(FATAL_ERROR "no header installed in include/${folder}")
    endif()
    foreach(header IN LISTS headers)
      string(APPEND text "#include \"${header}\"\n")
    endforeach()
  endforeach()
  file(WRITE ${out} "${text}")
endfunction()

include_every_header(${CMAKE_BINARY_DIR}/every_header.cpp gaitscope)
add_executable(walk_consumer walk_consumer.cpp ${CMAKE_BINARY_DIR}/every_header.cpp)
target_link_libraries(walk_consumer PRIVATE gaitscope::solver gaitscope::analysis gaitscope::io
                                            gaitscope::fit gaitscope::sweep gaitscope::report)
target_compile_definitions(walk_consumer PRIVATE
  GAITSCOPE_PACKAGE_DATA_DIR="${gaitscope_DATA_DIR}")

if(WITH_VTK)
  find_package(gaitscope ${GAITSCOPE_EXPECTED_VERSION} EXACT REQUIRED COMPONENTS vtk)
  include_every_header(${CMAKE_BINARY_DIR}/every_vtk_header.cpp gaitscope_views
                       gaitscope_export gaitscope_viewer gaitscope_atlas)
  add_executable(export_consumer export_consumer.cpp ${CMAKE_BINARY_DIR}/every_vtk_header.cpp)
  target_link_libraries(export_consumer PRIVATE gaitscope::export gaitscope::viewer
                                                gaitscope::atlas)
  target_compile_definitions(export_consumer PRIVATE
    GAITSCOPE_PACKAGE_DATA_DIR="${gaitscope_DATA_DIR}")
  vtk_module_autoinit(TARGETS export_consumer MODULES ${gaitscope_VTK_MODULES})
else()
  find_package(gaitscope QUIET COMPONENTS vtk)
  if(gaitscope_FOUND)
    message(FATAL_ERROR "a gaitscope built without VTK accepted COMPONENTS vtk")
  endif()
endif()
