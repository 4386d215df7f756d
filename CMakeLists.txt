cmake_minimum_required(VERSION 3.20)
# C is enabled because Debian's VTK MPI target needs it.
project(gaitscope VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GAITSCOPE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GAITSCOPE_BUILD_BENCH "Build the Google Benchmark programs" ON)
include(cmake/sanitizers.cmake)

find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonColor
  FiltersCore FiltersGeneral FiltersSources FiltersModeling FiltersGeometry
  ImagingCore IOImage IOXML IOMovie IOOggTheora
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation RenderingContext2D
  RenderingContextOpenGL2 ChartsCore ViewsContext2D InteractionStyle InteractionWidgets
  TestingRendering)

add_compile_options(-Wall -Wextra -Wpedantic)

add_subdirectory(core)
add_subdirectory(vtk_views)
add_subdirectory(app)

if(GAITSCOPE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GAITSCOPE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
gaitscope_sanitize_executables(${PROJECT_SOURCE_DIR})
