# fuzz_config (GAITSCOPE_FUZZ=ON, clang): the configuration reading under libFuzzer with
# ASan/UBSan. Run by scripts/fuzz (and so by scripts/test) on the seed corpus in corpus/ with
# the dictionary config.dict; see README.md.
add_executable(fuzz_config fuzz_config.cpp)
target_link_libraries(fuzz_config PRIVATE gaitscope_io)
target_link_options(fuzz_config PRIVATE -fsanitize=fuzzer)

# Prints the dictionary from core's key table (scripts/fuzz writes it to config.dict).
add_executable(fuzz_config_dictionary fuzz_config_dictionary.cpp)
target_link_libraries(fuzz_config_dictionary PRIVATE gaitscope_io gaitscope_sweep)
