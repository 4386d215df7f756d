find_package(GTest REQUIRED)
include(GoogleTest)

# gaitscope_gtest(NAME src... LIBS lib...): one GoogleTest executable, tests discovered at
# ctest time (so VTK tests that need the X server never run during the build). Every test
# may run the gaitscope executable (GAITSCOPE_EXE); a build without VTK has it too, with the
# commands that need no VTK.
function(gaitscope_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                             ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE
    GAITSCOPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GAITSCOPE_BINARY_DIR="${PROJECT_BINARY_DIR}"
    GAITSCOPE_EXE="$<TARGET_FILE:gaitscope>")
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 300 LABELS "${ARG_LABELS}")
  set_property(GLOBAL APPEND PROPERTY GAITSCOPE_GTEST_TARGETS ${name})
endfunction()

# Tests mirror the modules: each folder registers its own tests. First the layers without
# VTK and the commands that need none (also built with GAITSCOPE_WITH_VTK=OFF); none of
# these test programs may link VTK (architecture_no_vtk_links checks it).
add_subdirectory(params)
add_subdirectory(solver)
add_subdirectory(analysis)
add_subdirectory(sweep)
add_subdirectory(fit)
add_subdirectory(io)
add_subdirectory(report)
add_subdirectory(cli)
get_property(GAITSCOPE_TESTS_WITHOUT_VTK GLOBAL PROPERTY GAITSCOPE_GTEST_TARGETS)
if(GAITSCOPE_WITH_VTK)
  add_subdirectory(support)
  add_subdirectory(views)
  add_subdirectory(export)
  add_subdirectory(viewer)
  add_subdirectory(atlas)
  add_subdirectory(report/cli) # `gaitscope report` end to end: the pictures need VTK
endif()
add_subdirectory(architecture)
add_subdirectory(install)
