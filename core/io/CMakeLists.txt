# gaitscope_io: output targets (atomic files and folders, devices, FIFOs), signal clean-up,
# the frame CSV, the configuration JSON (read, with every message, and write), the ParaView
# script text and finding the installed data. Analysis + nlohmann-json.
gaitscope_library(NAME io PUBLIC gaitscope_analysis nlohmann_json::nlohmann_json)
# Where the shipped data (data/) is found: GAITSCOPE_DATA_DIR, then the installation the
# executable runs from (<prefix>/<bin> -> <prefix>/<data>), then the prefix configured here,
# then the source tree (a build that is not installed); see dataDirectoryCandidates().
target_compile_definitions(gaitscope_io PRIVATE
  GAITSCOPE_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  GAITSCOPE_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/gaitscope"
  GAITSCOPE_INSTALL_BINDIR="${CMAKE_INSTALL_BINDIR}"
  GAITSCOPE_INSTALL_DATA_SUBDIR="${GAITSCOPE_INSTALL_DATA_SUBDIR}")
