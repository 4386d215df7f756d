# VTK code built on core output, as three libraries (docs/architecture.md):
#   views  - pipelines, offscreen rendering, the dashboard (depends on core)
#   export - ParaView/OpenSim/CSV writers (depends on core; never on the viewer)
#   viewer - the interactive inspector (depends on views)
#   atlas  - parameter sweeps on every core and MPI rank (depends on core and export)
add_subdirectory(views)
add_subdirectory(export)
add_subdirectory(viewer)
add_subdirectory(atlas)
