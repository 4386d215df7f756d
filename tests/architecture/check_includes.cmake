# Fails when a source file includes across a forbidden edge of the module graph
# (docs/architecture.md):
#   core            -> nothing but the standard library and GLM (no VTK, no JSON, no module)
#   vtk_views/views -> core
#   vtk_views/export-> core, views' public headers
#   vtk_views/viewer-> core, views
#   vtk_views/atlas -> core, views' public headers (the output targets), TBB, MPI
#   app/config      -> core, nlohmann-json (no VTK, no CLI11: the fuzz tree builds it alone)
#   app             -> anything
# Usage: cmake -DROOT=<tree> -P check_includes.cmake
if(NOT ROOT)
  message(FATAL_ERROR "check_includes.cmake: pass -DROOT=<source tree>")
endif()

# module folder ~ include pattern it must not use ~ why
set(rules
  "core~vtk[A-Za-z0-9_]*\\.h~core is VTK-free"
  "core~nlohmann/~core reads no JSON (the app does)"
  "core~(tbb/|oneapi/|mpi\\.h|omp\\.h)~core is plain sequential code (the atlas module runs it in parallel)"
  "core~gaitscope_(views|export|viewer|atlas)/~core includes no module above it"
  "vtk_views/views~gaitscope_(viewer|export|atlas)/~views never include the viewer, export or atlas"
  "vtk_views/export~gaitscope_(viewer|atlas)/~export never includes the viewer or the atlas"
  "vtk_views/viewer~gaitscope_(export|atlas)/~the viewer never includes export or the atlas"
  "vtk_views/atlas~gaitscope_(viewer|export)/~the atlas never includes the viewer or export"
  "app/config~vtk[A-Za-z0-9_]*\\.h|gaitscope_(views|export|viewer|atlas)/|CLI/~the configuration library is core and JSON only")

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
file(GLOB_RECURSE sources "${ROOT}/vtk_views/*.h" "${ROOT}/vtk_views/*.cpp" "${ROOT}/app/*.cpp"
     "${ROOT}/app/*.h")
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
