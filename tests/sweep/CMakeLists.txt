# gaitscope_sweep: the atlas grid and its cells.
gaitscope_gtest(sweep_atlas_test SOURCES sweep_atlas_grid_test.cpp sweep_atlas_cell_test.cpp
                sweep_atlas_cells_test.cpp
                LIBS gaitscope_sweep gaitscope_io)
