# `cmake --install <build> --prefix <P>` (docs/install.md): the executable in <P>/bin, the
# data in <P>/share/gaitscope (where an installed executable looks first), the libraries and
# their headers (each library installs its own: cmake/gaitscope_library.cmake) and the CMake
# package gaitscope in <P>/lib/cmake/gaitscope:
#   find_package(gaitscope)                  gaitscope::params, solver, analysis, sweep, fit, io,
#                                            report
#   find_package(gaitscope COMPONENTS vtk)   also gaitscope::views, export, viewer, atlas
include(CMakePackageConfigHelpers)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/normative ${PROJECT_SOURCE_DIR}/data/presets
        DESTINATION ${GAITSCOPE_INSTALL_DATA_SUBDIR})
install(FILES ${PROJECT_SOURCE_DIR}/data/default.json DESTINATION ${GAITSCOPE_INSTALL_DATA_SUBDIR})

set(GAITSCOPE_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/gaitscope)
install(EXPORT gaitscopeTargets NAMESPACE gaitscope:: FILE gaitscopeTargets.cmake
        DESTINATION ${GAITSCOPE_INSTALL_CMAKEDIR})
if(GAITSCOPE_WITH_VTK)
  install(EXPORT gaitscopeVtkTargets NAMESPACE gaitscope:: FILE gaitscopeVtkTargets.cmake
          DESTINATION ${GAITSCOPE_INSTALL_CMAKEDIR})
endif()

# What the package's config file needs to find the dependencies the same way.
get_property(GAITSCOPE_NLOPT_TARGET GLOBAL PROPERTY GAITSCOPE_NLOPT_TARGET)
set(GAITSCOPE_PACKAGE_VTK_COMPONENTS ${GAITSCOPE_VTK_COMPONENTS})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/gaitscopeConfig.cmake.in
  ${PROJECT_BINARY_DIR}/gaitscopeConfig.cmake
  INSTALL_DESTINATION ${GAITSCOPE_INSTALL_CMAKEDIR}
  PATH_VARS GAITSCOPE_INSTALL_DATA_SUBDIR CMAKE_INSTALL_BINDIR)
# 0.x: a new minor version may change the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/gaitscopeConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/gaitscopeConfig.cmake
              ${PROJECT_BINARY_DIR}/gaitscopeConfigVersion.cmake
        DESTINATION ${GAITSCOPE_INSTALL_CMAKEDIR})
