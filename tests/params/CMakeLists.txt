# gaitscope_params: the key table, ranges, messages.
gaitscope_gtest(params_keys_test SOURCES params_keys_test.cpp LIBS gaitscope_params gaitscope_solver)
# params::NumericKey: lookup, get/set, bounds.
gaitscope_gtest(params_numeric_key_test SOURCES params_numeric_key_test.cpp LIBS gaitscope_params)
