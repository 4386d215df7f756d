# gaitscope_config: the configuration document and --set overrides into a validated model
# (JSON parsing, key types, messages). Core + nlohmann-json only, no VTK and no CLI11, so the
# gaitscope executable and the fuzz target (tests/fuzz/) link the same code, and a fuzz tree
# builds without VTK. Public headers: include/gaitscope_config/.
add_library(gaitscope_config STATIC
  src/config.cpp
  src/config_json.cpp
  src/config_schema.cpp
  src/suggestion.cpp
)
target_include_directories(gaitscope_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                            PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(gaitscope_config PUBLIC gaitscope_core nlohmann_json::nlohmann_json)
