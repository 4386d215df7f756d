# Each subcommand is its own cmd_*.cpp; the glob keeps the command list in one place (main.cpp).
file(GLOB GAITSCOPE_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(gaitscope ${GAITSCOPE_APP_SOURCES})
target_include_directories(gaitscope PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gaitscope PRIVATE gaitscope_atlas gaitscope_viewer gaitscope_export gaitscope_views
                                        gaitscope_fit gaitscope_sweep gaitscope_report gaitscope_io CLI11::CLI11
                                        nlohmann_json::nlohmann_json)
vtk_module_autoinit(TARGETS gaitscope MODULES ${VTK_LIBRARIES})
