# gaitscope_library(NAME <name> [FOLDER <dir>] [PUBLIC <targets>...] [PRIVATE <targets>...])
# One library of gaitscope's layers: a static library gaitscope_<name> (alias
# gaitscope::<name>) from <dir>/src/*.cpp (and any extra sources added later), public
# headers in <dir>/include/ (installed as include/...), src/ private. Installed and
# exported into the gaitscope CMake package (cmake/gaitscope_install.cmake).
include_guard(GLOBAL)
include(GNUInstallDirs)

# gaitscope_install_library(<target> NAME <name> FOLDER <dir> EXPORT <export set>)
# Makes an existing library installable as gaitscope::<name>: the alias for the build
# tree, <dir>/include/ as its public headers (the build tree's folder, the installed
# include/ once installed), the library and its headers installed, the target in <export
# set> (gaitscopeTargets: no VTK; gaitscopeVtkTargets: the VTK modules).
function(gaitscope_install_library target)
  cmake_parse_arguments(ARG "" "NAME;FOLDER;EXPORT" "" ${ARGN})
  add_library(gaitscope::${ARG_NAME} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${ARG_NAME})
  target_include_directories(${target}
    PUBLIC $<BUILD_INTERFACE:${ARG_FOLDER}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  install(TARGETS ${target} EXPORT ${ARG_EXPORT}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${ARG_FOLDER}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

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
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} PRIVATE ${ARG_FOLDER}/src)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  gaitscope_install_library(${target} NAME ${ARG_NAME} FOLDER ${ARG_FOLDER} EXPORT gaitscopeTargets)
  set_property(GLOBAL APPEND PROPERTY GAITSCOPE_CORE_LIBRARIES ${target})
endfunction()
