# `cmake --install` into a temporary prefix, a project outside the tree built against it
# with find_package(gaitscope) (consumer/), and the installed executable finding the
# installed data (install_test.cmake says what is checked).
get_directory_property(_compile_options DIRECTORY ${PROJECT_SOURCE_DIR} COMPILE_OPTIONS)
get_directory_property(_link_options DIRECTORY ${PROJECT_SOURCE_DIR} LINK_OPTIONS)
list(JOIN _compile_options " " _compile_options)
list(JOIN _link_options " " _link_options)
string(TOUPPER "${CMAKE_BUILD_TYPE}" _build_type)
add_test(NAME install_find_package
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DBUILD_EXE=$<TARGET_FILE:gaitscope>
    -DVERSION=${PROJECT_VERSION}
    -DWITH_VTK=${GAITSCOPE_WITH_VTK}
    -DDATA_SUBDIR=${GAITSCOPE_INSTALL_DATA_SUBDIR}
    -DBINDIR=${CMAKE_INSTALL_BINDIR}
    -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
    # The consumer is built the way this tree was: same compilers, launcher, flags.
    -DC_COMPILER=${CMAKE_C_COMPILER}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    "-DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
    -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
    "-DCXX_FLAGS=${_compile_options}"
    "-DCONFIG_CXX_FLAGS=${CMAKE_CXX_FLAGS_${_build_type}}"
    "-DLINK_FLAGS=${_link_options}"
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(install_find_package PROPERTIES TIMEOUT 600 LABELS install)
