# Finds what the Python module needs (python/): Debian's /usr/bin/python3 with numpy, its
# development files and pybind11 (Debian's pybind11-dev: find_package(pybind11 CONFIG)).
# Another python3 may come first on PATH (a pyenv without numpy): unless the user chose one
# (-DPython3_EXECUTABLE=...), /usr/bin/python3 is used when it exists.
# Sets GAITSCOPE_PYTHON_FOUND, and says why not when it is OFF.
include_guard(GLOBAL)
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the gaitscope module is built for")
endif()
set(GAITSCOPE_PYTHON_FOUND OFF)
find_package(Python3 QUIET COMPONENTS Interpreter Development.Module NumPy)
if(Python3_FOUND AND Python3_NumPy_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
  if(pybind11_FOUND)
    set(GAITSCOPE_PYTHON_FOUND ON)
  else()
    set(_gaitscope_python_missing "pybind11 (apt-get install pybind11-dev)")
  endif()
else()
  set(_gaitscope_python_missing "Python 3 with numpy and its headers (apt-get install python3-dev python3-numpy)")
endif()
if(GAITSCOPE_PYTHON_FOUND)
  message(STATUS "gaitscope python: ${Python3_EXECUTABLE} ${Python3_VERSION}, numpy ${Python3_NumPy_VERSION}, pybind11 ${pybind11_VERSION}")
else()
  message(STATUS "gaitscope python: not built: ${_gaitscope_python_missing} not found")
endif()
