# gaitscope_params: the walk's parameters, the one key table, range validation. Standard
# library only.
gaitscope_library(NAME params)
