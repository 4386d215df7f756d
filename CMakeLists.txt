cmake_minimum_required(VERSION 3.20)
# C is enabled because MPI's C API (find_package(MPI COMPONENTS C), core/sweep) needs it.
project(gaitscope VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GAITSCOPE_FUZZ "Build the libFuzzer target fuzz_config (needs clang; see tests/fuzz/)" OFF)
# A fuzz tree needs only the libraries without VTK (fuzz_config reads configurations).
if(GAITSCOPE_FUZZ)
  set(_gaitscope_vtk_default OFF)
else()
  set(_gaitscope_vtk_default ON)
endif()
option(GAITSCOPE_WITH_VTK
       "Build the VTK modules and the commands that need them (OFF: the libraries without VTK, the gaitscope executable with simulate, check, keys and fit, and their tests)"
       ${_gaitscope_vtk_default})
option(GAITSCOPE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GAITSCOPE_BUILD_BENCH "Build the Google Benchmark programs" ON)
include(cmake/python.cmake)
# Not in sanitized or fuzz trees: an instrumented extension cannot load into /usr/bin/python3.
set(_gaitscope_python_default ${GAITSCOPE_PYTHON_FOUND})
if(GAITSCOPE_SANITIZE OR GAITSCOPE_FUZZ)
  set(_gaitscope_python_default OFF)
endif()
option(GAITSCOPE_WITH_PYTHON
       "Build the Python module (import gaitscope; build/python/) and its ParaView plugin"
       ${_gaitscope_python_default})
include(cmake/sanitizers.cmake)
include(cmake/fuzz.cmake)
include(GNUInstallDirs)
# The installed data (normative/, presets/, default.json), relative to the install prefix;
# the executable finds it from where it is installed (core/io, data_paths.h).
set(GAITSCOPE_INSTALL_DATA_SUBDIR ${CMAKE_INSTALL_DATADIR}/gaitscope)

find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
# The VTK modules gaitscope's VTK libraries use (also what the installed package asks for).
set(GAITSCOPE_VTK_COMPONENTS
    CommonCore CommonDataModel CommonExecutionModel CommonColor
    FiltersCore FiltersGeneral FiltersSources FiltersModeling FiltersGeometry
    ImagingCore IOImage IOXML IOParallelXML IOMovie IOOggTheora ParallelCore
    RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation RenderingContext2D
    RenderingContextOpenGL2 ChartsCore ViewsContext2D InteractionStyle InteractionWidgets
    TestingRendering zlib)
if(GAITSCOPE_WITH_VTK)
  find_package(Threads REQUIRED)
  find_package(VTK 9.1 REQUIRED COMPONENTS ${GAITSCOPE_VTK_COMPONENTS})
endif()

add_compile_options(-Wall -Wextra -Wpedantic)

add_subdirectory(core)
if(GAITSCOPE_WITH_VTK)
  add_subdirectory(vtk_views)
else()
  message(STATUS "gaitscope: GAITSCOPE_WITH_VTK=OFF: no VTK libraries; the executable has "
                 "simulate, check, keys and fit; no benchmarks")
endif()
add_subdirectory(app)
if(GAITSCOPE_WITH_PYTHON)
  if(NOT GAITSCOPE_PYTHON_FOUND)
    message(FATAL_ERROR "GAITSCOPE_WITH_PYTHON is ON but ${_gaitscope_python_missing} was not found")
  endif()
  add_subdirectory(python)
endif()

if(GAITSCOPE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# The benchmarks measure the views and the executable's commands as well: VTK tree only.
if(GAITSCOPE_WITH_VTK AND GAITSCOPE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(GAITSCOPE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
include(cmake/gaitscope_install.cmake)
gaitscope_sanitize_executables(${PROJECT_SOURCE_DIR})
