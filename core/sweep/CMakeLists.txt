# gaitscope_sweep: the parameter atlas's grid, cells, table and the threaded evaluation of
# its cells (oneTBB). Analysis + oneTBB.
find_package(TBB REQUIRED)
gaitscope_library(NAME sweep PUBLIC gaitscope_analysis PRIVATE TBB::tbb)
