# gaitscope_analysis: metrics and their table, check, gait events and cycles, realism
# against normative data (parsed from a stream). Solver only.
gaitscope_library(NAME analysis PUBLIC gaitscope_solver)
