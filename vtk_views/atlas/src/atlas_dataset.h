#pragma once
// An atlas (or a piece or a block of it) as VTK image data, and back. The layout (docs/atlas.md):
// points = cells of the grid (x = first swept key, fastest), origin = the MINs, spacing =
// the steps; one point array per numeric column (flags as UInt8, metrics as Float64, NaN
// where absent); field data with the axes, the base configuration, the columns and units,
// (a block of a 4- to 6-key atlas) the block's indices of keys 4 to 6, and (complete atlas
// and blocks) the problem texts per cell.

#include <optional>
#include <string>

#include "gaitscope/sweep/atlas_cells.h"
#include "gaitscope/sweep/atlas_table.h"
#include "vti_stream.h"

class vtkImageData;

namespace gaitscope::views::atlas_detail {

/// The first three axes' whole extent.
Extent wholeExtent(const sweep::AtlasGrid& grid);

/// Blocks of a 4- to 6-key atlas: one 3-D image per combination of keys 4 to 6 (1 for an
/// atlas of up to three keys).
std::int64_t blockCount(const sweep::AtlasGrid& grid);
/// Indices of keys 4 to 6 of block `block` (key 4 fastest).
std::array<int, 3> blockIndices(const sweep::AtlasGrid& grid, std::int64_t block);

/// The image of `extent` of block `block` (0 for up to three keys), its arrays read from
/// `store` when written; `withTexts` adds the per-cell problem_key/problem field arrays.
VtiImage atlasImage(const sweep::AtlasGrid& grid, const sweep::AtlasCellStore& store,
                    const Extent& extent, std::int64_t block, bool withTexts);

/// The atlas stored in `image` (a complete atlas.vti, or a block: its cells are copied into
/// `table`, which the first block creates). Throws AtlasUsageError (Input::Folder) whose
/// detail starts with `source` when an array is missing or inconsistent.
void atlasFromImage(vtkImageData* image, const std::string& source,
                    std::optional<sweep::AtlasTable>& table);

} // namespace gaitscope::views::atlas_detail
