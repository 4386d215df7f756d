# gaitscope_library(NAME <name> [FOLDER <dir>] [PUBLIC <targets>...] [PRIVATE <targets>...])
# One library of gaitscope's layers: a static library gaitscope_<name> (alias
# gaitscope::<name>) from <dir>/src/*.cpp (and any extra sources added later), public
# headers in <dir>/include/ (installed as include/...), src/ private. Installed and
# exported into the gaitscope CMake package (cmake/gaitscopeConfig.cmake.in).
include_guard(GLOBAL)
include(GNUInstallDirs)

function(gaitscope_library)
  cmake_parse_arguments(ARG "" "NAME;FOLDER" "PUBLIC;PRIVATE;SOURCES" ${ARGN})
  if(NOT ARG_FOLDER)
    set(ARG_FOLDER ${CMAKE_CURRENT_SOURCE_DIR})
  endif()
  set(target gaitscope_${ARG_NAME})
  if(NOT ARG_SOURCES)
    file(GLOB ARG_SOURCES CONFIGURE_DEPENDS ${ARG_FOLDER}/src/*.cpp)
  endif()
  add_library(${target} STATIC ${ARG_SOURCES})
  add_library(gaitscope::${ARG_NAME} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${ARG_NAME} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target}
    PUBLIC $<BUILD_INTERFACE:${ARG_FOLDER}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${ARG_FOLDER}/src)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  install(TARGETS ${target} EXPORT gaitscopeTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${ARG_FOLDER}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  set_property(GLOBAL APPEND PROPERTY GAITSCOPE_CORE_LIBRARIES ${target})
endfunction()
