# The Python package `gaitscope` (docs/python.md). In the build tree it is importable from
# build/python/ (PYTHONPATH=build/python /usr/bin/python3 -c "import gaitscope"):
#   gaitscope/__init__.py ...  the Python API (copied from python/gaitscope/)
#   gaitscope/_core.*.so       keys, simulate, check, atlas, fit: core libraries only, no VTK
#   gaitscope/_render.*.so     render and export (VTK), imported on first use only
# plus the ParaView plugin (python/paraview/gaitscope_paraview.py -> build/python/plugins/) and
# the sitecustomize.py that lets ParaView 5.11 load it under Python 3.11
# (-> build/python/paraview-site/; scripts/paraview-gaitscope puts both in place).
include(GNUInstallDirs)
set(GAITSCOPE_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)
set(package_dir ${GAITSCOPE_PYTHON_DIR}/gaitscope)

file(GLOB package_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gaitscope/*.py)
set(package_copies "")
foreach(source IN LISTS package_sources ITEMS ${CMAKE_CURRENT_SOURCE_DIR}/paraview/gaitscope_paraview.py
                             ${CMAKE_CURRENT_SOURCE_DIR}/paraview/sitecustomize.py)
  get_filename_component(name ${source} NAME)
  if(name STREQUAL "gaitscope_paraview.py")
    set(copy ${GAITSCOPE_PYTHON_DIR}/plugins/${name})
  elseif(name STREQUAL "sitecustomize.py")
    set(copy ${GAITSCOPE_PYTHON_DIR}/paraview-site/${name})
  else()
    set(copy ${package_dir}/${name})
  endif()
  add_custom_command(OUTPUT ${copy} COMMAND ${CMAKE_COMMAND} -E copy ${source} ${copy}
                     DEPENDS ${source} COMMENT "gaitscope python: ${name}")
  list(APPEND package_copies ${copy})
endforeach()
add_custom_target(gaitscope_python_package ALL DEPENDS ${package_copies})

pybind11_add_module(gaitscope_python_core MODULE src/core_module.cpp src/errors.cpp
                     src/config_input.cpp)
set_target_properties(gaitscope_python_core PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_link_libraries(gaitscope_python_core PRIVATE gaitscope_io gaitscope_sweep gaitscope_fit)
add_dependencies(gaitscope_python_core gaitscope_python_package)

set(GAITSCOPE_PYTHON_RENDER OFF)
if(GAITSCOPE_WITH_VTK)
  set(GAITSCOPE_PYTHON_RENDER ON)
  # The views and export are static: linked into a shared module, they need PIC.
  set_target_properties(gaitscope_views gaitscope_export PROPERTIES POSITION_INDEPENDENT_CODE ON)
  pybind11_add_module(gaitscope_python_render MODULE render/render_module.cpp src/errors.cpp
                       src/config_input.cpp)
  target_include_directories(gaitscope_python_render PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  set_target_properties(gaitscope_python_render PROPERTIES OUTPUT_NAME _render
                        LIBRARY_OUTPUT_DIRECTORY ${package_dir})
  target_link_libraries(gaitscope_python_render PRIVATE gaitscope_export gaitscope_views
                                                        gaitscope_io gaitscope_fit gaitscope_sweep)
  add_dependencies(gaitscope_python_render gaitscope_python_package)
endif()

# Installed into the prefix's Python path: Debian's python3 reads /usr/lib/python3/dist-packages
# and, for other prefixes, <prefix>/lib/python3.X/dist-packages (/usr/local/... by default).
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(_python_default_dir lib/python3/dist-packages)
else()
  set(_python_default_dir lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)
endif()
set(GAITSCOPE_PYTHON_INSTALL_DIR ${_python_default_dir} CACHE STRING
    "Where cmake --install puts the gaitscope Python package (relative to the prefix)")
install(FILES ${package_sources} DESTINATION ${GAITSCOPE_PYTHON_INSTALL_DIR}/gaitscope)
install(TARGETS gaitscope_python_core LIBRARY DESTINATION ${GAITSCOPE_PYTHON_INSTALL_DIR}/gaitscope)
if(GAITSCOPE_PYTHON_RENDER)
  install(TARGETS gaitscope_python_render LIBRARY DESTINATION ${GAITSCOPE_PYTHON_INSTALL_DIR}/gaitscope)
endif()
install(FILES paraview/gaitscope_paraview.py DESTINATION ${CMAKE_INSTALL_DATADIR}/gaitscope/paraview-plugins)
install(FILES paraview/sitecustomize.py DESTINATION ${CMAKE_INSTALL_DATADIR}/gaitscope/paraview-site)
