# The solver: standard library + GLM only (no VTK).
add_library(gaitscope_core STATIC
  src/parameters.cpp
  src/keys.cpp
  src/validation.cpp
  src/kinematics.cpp
  src/walk.cpp
  src/walk_states.cpp
  src/body.cpp
  src/metrics.cpp
  src/check.cpp
  src/metric_table.cpp
  src/csv.cpp
  src/normative.cpp
  src/normative_paths.cpp
  src/gait_events.cpp
  src/gait_cycle.cpp
  src/realism.cpp
  src/realism_output.cpp
  src/atlas_grid.cpp
  src/atlas_cell.cpp
  src/atlas_table.cpp
  src/atlas_keys.cpp
)
target_include_directories(gaitscope_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(gaitscope_core PUBLIC glm::glm)
target_compile_definitions(gaitscope_core PUBLIC GLM_FORCE_XYZW_ONLY)
# Where the shipped data (data/normative/) is found from the build tree; see
# normativeDataDirectoryCandidates() for the installed and overridden locations.
set_source_files_properties(src/normative_paths.cpp PROPERTIES COMPILE_DEFINITIONS
  GAITSCOPE_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
