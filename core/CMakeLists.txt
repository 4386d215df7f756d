# The solver: standard library + GLM only (no VTK).
add_library(gaitscope_core STATIC
  src/parameters.cpp
  src/validation.cpp
  src/kinematics.cpp
  src/walk.cpp
  src/walk_states.cpp
  src/body.cpp
  src/metrics.cpp
  src/csv.cpp
  src/atlas_grid.cpp
  src/atlas_cell.cpp
  src/atlas_table.cpp
  src/atlas_vocabulary.cpp
)
target_include_directories(gaitscope_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(gaitscope_core PUBLIC glm::glm)
target_compile_definitions(gaitscope_core PUBLIC GLM_FORCE_XYZW_ONLY)
