# gaitscope_sweep: the parameter atlas's grid, cells and table. Analysis only.
gaitscope_library(NAME sweep PUBLIC gaitscope_analysis)
