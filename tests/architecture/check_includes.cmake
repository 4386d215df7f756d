# Fails when a source file includes across a forbidden edge of the layer graph
# (docs/architecture.md). Lowest first; each may use only what is listed:
#   core/params     -> the standard library
#   core/solver     -> params, GLM
#   core/analysis   -> solver, params
#   core/sweep      -> analysis and below, oneTBB, MPI
#   core/fit        -> analysis and below, NLopt
#   core/io         -> analysis and below, nlohmann-json
#   core/report     -> io and below (never sweep or fit)
#   core (all)      -> never VTK, CLI11 or a vtk_views module
#   vtk_views/views -> core, VTK
#   vtk_views/export-> core, views' public headers
#   vtk_views/viewer-> core, views
#   vtk_views/atlas -> core, views' public headers
#   app             -> anything
# Usage: cmake -DROOT=<tree> -P check_includes.cmake
if(NOT ROOT)
  message(FATAL_ERROR "check_includes.cmake: pass -DROOT=<source tree>")
endif()

# module folder ~ include pattern it must not use ~ why
set(rules
  "core~vtk[A-Za-z0-9_]*\\.h~core is VTK-free"
  "core~CLI/~core parses no command line (the app does)"
  "core~gaitscope_(views|export|viewer|atlas)/~core includes no module above it"
  "core/params~gaitscope/(solver|analysis|sweep|fit|io|report)/|glm/|nlohmann/|tbb/|oneapi/|mpi\\.h~params is the bottom layer: standard library only"
  "core/solver~gaitscope/(analysis|sweep|fit|io|report)/|nlohmann/|tbb/|oneapi/|mpi\\.h~the solver includes only params and GLM"
  "core/analysis~gaitscope/(sweep|fit|io|report)/|nlohmann/|tbb/|oneapi/|mpi\\.h~the analysis includes only the solver and params"
  "core/sweep~gaitscope/(fit|io|report)/|nlohmann/~the sweep includes the analysis and below (and oneTBB, MPI)"
  "core/fit~gaitscope/(sweep|io|report)/|nlohmann/|tbb/|oneapi/|mpi\\.h~the fit includes the analysis and below (and NLopt)"
  "core/io~gaitscope/(sweep|fit|report)/|tbb/|oneapi/|mpi\\.h~io includes the analysis and below (and nlohmann-json)"
  "core/report~gaitscope/(sweep|fit)/|tbb/|oneapi/|mpi\\.h~the report includes io and below"
  "vtk_views/views~gaitscope_(viewer|export|atlas)/~views never include the viewer, export or atlas"
  "vtk_views/export~gaitscope_(viewer|atlas)/~export never includes the viewer or the atlas"
  "vtk_views/viewer~gaitscope_(export|atlas)/~the viewer never includes export or the atlas"
  "vtk_views/atlas~gaitscope_(viewer|export)/~the atlas never includes the viewer or export")

set(violations "")
foreach(rule IN LISTS rules)
  string(REPLACE "~" ";" parts "${rule}")
  list(GET parts 0 folder)
  list(GET parts 1 pattern)
  list(GET parts 2 why)
  file(GLOB_RECURSE sources "${ROOT}/${folder}/*.h" "${ROOT}/${folder}/*.hpp"
       "${ROOT}/${folder}/*.cpp")
  foreach(source IN LISTS sources)
    file(STRINGS "${source}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]")
    foreach(line IN LISTS lines)
      if(line MATCHES "[<\"](${pattern})")
        file(RELATIVE_PATH relative "${ROOT}" "${source}")
        string(APPEND violations "  ${relative}: ${line}  (${why})\n")
      endif()
    endforeach()
  endforeach()
endforeach()

# A library's private src/ headers are not visible to another module: including one by a
# relative path across modules is also an edge violation.
file(GLOB_RECURSE sources "${ROOT}/core/*.h" "${ROOT}/core/*.cpp" "${ROOT}/vtk_views/*.h"
     "${ROOT}/vtk_views/*.cpp" "${ROOT}/app/*.cpp" "${ROOT}/app/*.h")
foreach(source IN LISTS sources)
  file(STRINGS "${source}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"[^\"]*\\.\\./")
  foreach(line IN LISTS lines)
    file(RELATIVE_PATH relative "${ROOT}" "${source}")
    string(APPEND violations "  ${relative}: ${line}  (a relative include reaches into another module)\n")
  endforeach()
endforeach()

if(violations)
  message(FATAL_ERROR "includes across forbidden module edges:\n${violations}")
endif()
message(STATUS "module edges: no forbidden include in ${ROOT}")
