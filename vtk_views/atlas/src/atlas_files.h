#pragma once
// The text files of an atlas folder: README.txt, open_in_paraview.py and, for four to six
// keys, the atlas.pvd collection of blocks. Each write is checked and throws
// OutputWriteError naming the file.

#include <filesystem>
#include <string>

#include "gaitscope/analysis/check.h"
#include "gaitscope/sweep/atlas.h"
#include "gaitscope/sweep/atlas_cells.h"

namespace gaitscope::views::atlas_detail {

/// Writes `text` to `path` (a file inside the staging folder), checked.
void writeAtlasText(const std::filesystem::path& path, const std::string& text);

/// README.txt: the files, the grid, the base configuration, what check was given (the
/// normative reference), units and conventions.
void writeAtlasReadme(const std::filesystem::path& path, const sweep::AtlasGrid& grid,
                      const sweep::AtlasCounts& counts, const analysis::CheckOptions& check);
/// open_in_paraview.py for this atlas's keys, values, units and metrics with their colour
/// scales over every cell of `store` (read a chunk at a time) (atlas_script.cpp); for 4 to
/// 6 keys writeAtlasBlocksScript's.
void writeAtlasParaViewScript(const std::filesystem::path& path, const sweep::AtlasGrid& grid,
                              const sweep::AtlasCellStore& store);
/// Python functions both atlas scripts define after the shared prelude
/// (atlas_script_body.cpp): feasible_cells(source, association).
const char* atlasScriptHelpers();
/// The Python after the constants of writeAtlasParaViewScript (atlas_script_body.cpp).
const char* atlasScriptBody();
/// open_in_paraview.py of a 4- to 6-key atlas: atlas.pvd, the 4th key as time
/// (atlas_block_script.cpp).
void writeAtlasBlocksScript(const std::filesystem::path& path, const sweep::AtlasGrid& grid);

/// The file of block `block` of a 4- to 6-key atlas, relative to the folder.
std::string atlasBlockFile(const sweep::AtlasGrid& grid, std::int64_t block);
/// atlas.pvd: every block, the 4th key's value as its time step, keys 5 and 6 as its part.
void writeAtlasCollection(const std::filesystem::path& path, const sweep::AtlasGrid& grid);

} // namespace gaitscope::views::atlas_detail
