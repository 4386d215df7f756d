# The configuration reading (JSON, --set, messages) is its own library, gaitscope_config,
# shared with the fuzz target; the executable is the rest (commands, flags, exit codes).
add_subdirectory(config)
if(NOT GAITSCOPE_WITH_VTK)
  return()
endif()

# Each subcommand is its own cmd_*.cpp; the glob keeps the command list in one place (main.cpp).
file(GLOB GAITSCOPE_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(gaitscope ${GAITSCOPE_APP_SOURCES})
target_include_directories(gaitscope PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# NLopt (fit's optimiser): Debian's libnlopt-cxx-dev ships NLoptConfig.cmake (target
# NLopt::nlopt_cxx), libnlopt-dev alone NLopt::nlopt; pkg-config `nlopt` as a fallback.
find_package(NLopt CONFIG QUIET)
if(TARGET NLopt::nlopt_cxx)
  set(GAITSCOPE_NLOPT NLopt::nlopt_cxx)
elseif(TARGET NLopt::nlopt)
  set(GAITSCOPE_NLOPT NLopt::nlopt)
else()
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)
  set(GAITSCOPE_NLOPT PkgConfig::NLOPT)
endif()
target_link_libraries(gaitscope PRIVATE gaitscope_atlas gaitscope_viewer gaitscope_export gaitscope_views
                                        gaitscope_config gaitscope_core CLI11::CLI11
                                        nlohmann_json::nlohmann_json ${GAITSCOPE_NLOPT})
vtk_module_autoinit(TARGETS gaitscope MODULES ${VTK_LIBRARIES})
