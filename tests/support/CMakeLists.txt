# Shared test helpers: image comparison against tests/baselines/ (views and viewer tests)
# and the command-line runner (cli_support.h, header only).
add_library(gaitscope_test_images STATIC image_compare.cpp)
target_include_directories(gaitscope_test_images PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(gaitscope_test_images PRIVATE
  GAITSCOPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GAITSCOPE_BINARY_DIR="${PROJECT_BINARY_DIR}")
target_link_libraries(gaitscope_test_images PUBLIC gaitscope_views GTest::gtest)
