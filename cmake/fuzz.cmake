# GAITSCOPE_FUZZ=ON: the libFuzzer target fuzz_config (tests/fuzz/). Needs clang (libFuzzer
# is part of clang's runtime: Debian's clang + libclang-rt-14-dev). Every target of the tree
# gets libFuzzer's coverage instrumentation; with cmake/sanitizers.cmake (address,undefined
# unless GAITSCOPE_SANITIZE says otherwise) a memory error or undefined behaviour is a crash
# the fuzzer reports. Such a tree has no VTK by default (GAITSCOPE_WITH_VTK=OFF), e.g.
#   cmake -S . -B build-fuzz -DGAITSCOPE_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang
if(GAITSCOPE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GAITSCOPE_FUZZ=ON needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: "
                        "configure a new build folder with -DCMAKE_CXX_COMPILER=clang++ "
                        "-DCMAKE_C_COMPILER=clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
