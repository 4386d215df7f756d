# The install test (CTest install_find_package, run by tests/install/CMakeLists.txt):
#  1. `cmake --install BUILD_DIR --prefix WORK_DIR/prefix`: the executable, the libraries, the
#     CMake package and the data, every data file byte for byte as in the source tree;
#  2. consumer/ configured outside the tree with find_package(gaitscope) against that prefix
#     (same compilers and flags as the build), built and run: it walks with the installed
#     solver (frames = the model's expected count, check passes, realism from the installed
#     data) and, with VTK, writes an export with the installed gaitscope::export;
#  3. the installed executable, with GAITSCOPE_DATA_DIR unset, after the prefix was moved:
#     `check --reference free --json` prints what the build's executable prints and the
#     library consumer's numbers; with its installed normative data damaged it fails
#     naming that file (so it read the moved prefix's data, not the source tree's nor the
#     configured prefix's).
foreach(variable BUILD_DIR SOURCE_DIR WORK_DIR BUILD_EXE VERSION DATA_SUBDIR BINDIR LIBDIR
                 CXX_COMPILER GENERATOR)
  if(NOT DEFINED ${variable} OR "${${variable}}" STREQUAL "")
    message(FATAL_ERROR "install_test.cmake: pass -D${variable}=...")
  endif()
endforeach()

# Runs a command; fails the test with its output unless it exits with `expect` (default 0).
# Leaves its standard output in `<prefix>_out`, its error in `<prefix>_err`.
function(run prefix)
  cmake_parse_arguments(ARG "" "EXPECT" "COMMAND" ${ARGN})
  if(NOT DEFINED ARG_EXPECT)
    set(ARG_EXPECT 0)
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=GAITSCOPE_DATA_DIR ${ARG_COMMAND}
                  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE status)
  if(NOT "${status}" STREQUAL "${ARG_EXPECT}")
    string(REPLACE ";" " " shown "${ARG_COMMAND}")
    message(FATAL_ERROR "${shown}\nexited with ${status}, expected ${ARG_EXPECT}\n"
                        "--- stdout:\n${out}\n--- stderr:\n${err}")
  endif()
  set(${prefix}_out "${out}" PARENT_SCOPE)
  set(${prefix}_err "${err}" PARENT_SCOPE)
endfunction()

function(expect_equal what actual expected)
  if(NOT "${actual}" STREQUAL "${expected}")
    message(FATAL_ERROR "${what}: got '${actual}', expected '${expected}'")
  endif()
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")

# 1. Install.
run(install COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
foreach(file "${BINDIR}/gaitscope" "${LIBDIR}/cmake/gaitscope/gaitscopeConfig.cmake"
             "${LIBDIR}/cmake/gaitscope/gaitscopeConfigVersion.cmake"
             "${LIBDIR}/cmake/gaitscope/gaitscopeTargets.cmake"
             "${LIBDIR}/libgaitscope_solver.a" "include/gaitscope/solver/walk.h")
  if(NOT EXISTS "${prefix}/${file}")
    message(FATAL_ERROR "not installed: ${file}")
  endif()
endforeach()
if(WITH_VTK AND NOT EXISTS "${prefix}/${LIBDIR}/cmake/gaitscope/gaitscopeVtkTargets.cmake")
  message(FATAL_ERROR "a build with VTK did not install gaitscopeVtkTargets.cmake")
endif()
if(NOT WITH_VTK AND EXISTS "${prefix}/${LIBDIR}/libgaitscope_views.a")
  message(FATAL_ERROR "a build without VTK installed a VTK library")
endif()
file(GLOB_RECURSE source_data RELATIVE "${SOURCE_DIR}/data" "${SOURCE_DIR}/data/*")
list(LENGTH source_data data_files)
foreach(file IN LISTS source_data)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${SOURCE_DIR}/data/${file}"
                          "${prefix}/${DATA_SUBDIR}/${file}" RESULT_VARIABLE different)
  if(different)
    message(FATAL_ERROR "data/${file} is not installed as ${DATA_SUBDIR}/${file}")
  endif()
endforeach()
message(STATUS "installed into ${prefix}: the executable, the libraries, the package, "
               "${data_files} data files")

# 2. A project outside the tree, against the installed package only.
set(consumer "${WORK_DIR}/consumer")
set(configure_args -S "${SOURCE_DIR}/tests/install/consumer" -B "${consumer}" -G "${GENERATOR}"
    "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
    "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}" "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}"
    "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_C_FLAGS=${CXX_FLAGS}"
    "-DCMAKE_EXE_LINKER_FLAGS=${LINK_FLAGS}" "-DGAITSCOPE_EXPECTED_VERSION=${VERSION}"
    "-DWITH_VTK=${WITH_VTK}")
if(C_COMPILER)
  list(APPEND configure_args "-DCMAKE_C_COMPILER=${C_COMPILER}")
endif()
if(BUILD_TYPE)
  string(TOUPPER "${BUILD_TYPE}" build_type)
  list(APPEND configure_args "-DCMAKE_CXX_FLAGS_${build_type}=${CONFIG_CXX_FLAGS}")
endif()
if(LAUNCHER)
  list(APPEND configure_args "-DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER}")
endif()
run(configure COMMAND ${CMAKE_COMMAND} ${configure_args})
run(build COMMAND ${CMAKE_COMMAND} --build "${consumer}")
run(walk COMMAND "${consumer}/walk_consumer")
string(JSON consumer_frames GET "${walk_out}" frames)
string(JSON consumer_passed GET "${walk_out}" passed)
string(JSON consumer_gps GET "${walk_out}" gps_sagittal_deg)
string(JSON consumer_normative GET "${walk_out}" normative_folder)
expect_equal("the consumer's normative folder" "${consumer_normative}"
             "${prefix}/${DATA_SUBDIR}/normative")
message(STATUS "walk_consumer: ${consumer_frames} frames, check passed ${consumer_passed}, "
               "sagittal GPS ${consumer_gps} deg against the installed data")
if(WITH_VTK)
  run(export COMMAND "${consumer}/export_consumer" "${WORK_DIR}/export")
  message(STATUS "${export_out}")
endif()

# 3. The installed executable, moved elsewhere: it finds the data installed beside it.
run(expected COMMAND "${BUILD_EXE}" check --reference free --json)
set(moved "${WORK_DIR}/moved")
file(RENAME "${prefix}" "${moved}")
set(exe "${moved}/${BINDIR}/gaitscope")
run(version COMMAND "${exe}" --version)
expect_equal("gaitscope --version" "${version_out}" "gaitscope ${VERSION}\n")
run(installed COMMAND "${exe}" check --reference free --json)
expect_equal("the installed check --json" "${installed_out}" "${expected_out}")
string(JSON installed_frames GET "${installed_out}" frames)
string(JSON installed_passed GET "${installed_out}" passed)
string(JSON installed_gps GET "${installed_out}" realism gps_sagittal_deg)
expect_equal("frames of the consumer and the executable" "${consumer_frames}" "${installed_frames}")
expect_equal("check's verdict" "${consumer_passed}" "${installed_passed}")
expect_equal("sagittal GPS" "${consumer_gps}" "${installed_gps}")
run(preset COMMAND "${exe}" check "${moved}/${DATA_SUBDIR}/presets/brisk.json")

set(normative "${moved}/${DATA_SUBDIR}/normative/schwartz2008-sagittal.csv")
file(RENAME "${normative}" "${normative}.good")
file(WRITE "${normative}" "not,the,normative,header\n")
run(damaged EXPECT 3 COMMAND "${exe}" check --reference free)
string(FIND "${damaged_err}" "${normative}" named)
if(named EQUAL -1)
  message(FATAL_ERROR "the installed executable did not read ${normative}:\n${damaged_err}")
endif()
file(RENAME "${normative}.good" "${normative}")
run(restored COMMAND "${exe}" check --reference free --json)
expect_equal("check --json with the data restored" "${restored_out}" "${expected_out}")
message(STATUS "the moved installed executable reads ${moved}/${DATA_SUBDIR}")

file(REMOVE_RECURSE "${WORK_DIR}")
