# Each subcommand is its own cmd_*.cpp; the glob keeps the command list in one place (main.cpp).
# The commands that draw or write VTK files (and their helpers) are built only with VTK;
# without it the executable has simulate, check, keys and fit (main.cpp says which need VTK).
file(GLOB GAITSCOPE_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(GAITSCOPE_APP_VTK_SOURCES cmd_render.cpp cmd_export.cpp cmd_view.cpp cmd_atlas.cpp
                              cmd_report.cpp report_pictures.cpp pdf_printer.cpp atlas_input.cpp
                              render_flags.cpp)
list(TRANSFORM GAITSCOPE_APP_VTK_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
if(NOT GAITSCOPE_WITH_VTK)
  list(REMOVE_ITEM GAITSCOPE_APP_SOURCES ${GAITSCOPE_APP_VTK_SOURCES})
endif()
add_executable(gaitscope ${GAITSCOPE_APP_SOURCES})
target_include_directories(gaitscope PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set(GAITSCOPE_APP_LIBRARIES gaitscope_fit gaitscope_sweep gaitscope_io CLI11::CLI11
                            nlohmann_json::nlohmann_json)
if(GAITSCOPE_WITH_VTK)
  list(PREPEND GAITSCOPE_APP_LIBRARIES gaitscope_atlas gaitscope_viewer gaitscope_export
                                       gaitscope_views gaitscope_report)
endif()
target_link_libraries(gaitscope PRIVATE ${GAITSCOPE_APP_LIBRARIES})
if(GAITSCOPE_WITH_VTK)
  target_compile_definitions(gaitscope PRIVATE GAITSCOPE_WITH_VTK=1)
  vtk_module_autoinit(TARGETS gaitscope MODULES ${VTK_LIBRARIES})
else()
  target_compile_definitions(gaitscope PRIVATE GAITSCOPE_WITH_VTK=0)
endif()
set_target_properties(gaitscope PROPERTIES EXPORT_NAME gaitscope)
install(TARGETS gaitscope EXPORT gaitscopeTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
