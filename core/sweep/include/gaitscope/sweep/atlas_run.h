#pragma once
/// @file atlas_run.h
/// What made an atlas, as its folder's `atlas.run` says it: the gaitscope version, the
/// sweeps, what check was given, the chunking and every key of the base configuration, one
/// `name = value` line each. `--resume` continues a folder only when its atlas.run is the
/// one the command would write; otherwise it names the lines that differ. And atlas.csv,
/// streamed from the records in cell order.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "gaitscope/analysis/check.h"
#include "gaitscope/sweep/atlas.h"
#include "gaitscope/sweep/atlas_cells.h"

namespace gaitscope::sweep {

/// The text of atlas.run for `grid` computed with `check`.
std::string atlasRunText(const AtlasGrid& grid, const analysis::CheckOptions& check);

/// One phrase per line that differs between the atlas.run `there` (a folder's) and `here`
/// (this command's): "sweep 2: theta_max_deg=20:40:4 in the folder, theta_max_deg=20:40:5
/// now". Empty when they are the same.
std::vector<std::string> atlasRunDifferences(std::string_view there, std::string_view here);

/// Writes atlas.csv of a complete store, streamed in cell order. Throws AtlasWriteError.
void writeAtlasCsv(const std::filesystem::path& path, const AtlasGrid& grid,
                   const AtlasCellStore& store);

} // namespace gaitscope::sweep
