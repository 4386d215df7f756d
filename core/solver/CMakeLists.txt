# gaitscope_solver: frames, leg kinematics, the walk and its model variants (each in
# variants/<name>/, behind the variant interface). Model + GLM.
file(GLOB _solver_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/variants/*/*.cpp)
gaitscope_library(NAME solver SOURCES ${_solver_sources} PUBLIC gaitscope_params glm::glm)
target_compile_definitions(gaitscope_solver PUBLIC GLM_FORCE_XYZW_ONLY)
file(GLOB _variant_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/variants/*)
target_include_directories(gaitscope_solver PRIVATE ${_variant_dirs})
