#pragma once
// An atlas (or one piece of it) as VTK image data, and back. The layout (docs/atlas.md):
// points = cells of the grid (x = first swept key, fastest), origin = the MINs, spacing =
// the steps; one point array per numeric column (flags as UInt8, metrics as Float64, NaN
// where absent); field data with the axes, the base configuration, the columns and units,
// and (complete atlas only) the problem texts per cell.

#include <string>

#include <vtkSmartPointer.h>

#include "atlas_compute.h"
#include "gaitscope/sweep/atlas_table.h"

class vtkImageData;

namespace gaitscope::views::atlas_detail {

/// The image data of `piece`; `withTexts` adds the per-cell problem_key/problem field arrays.
vtkSmartPointer<vtkImageData> makeAtlasImage(const sweep::AtlasGrid& grid, const AtlasPiece& piece,
                                             bool withTexts);

/// The atlas stored in `image` (a complete atlas.vti). Throws AtlasUsageError (Input::Folder)
/// whose detail starts with `source` when an array is missing or inconsistent.
sweep::AtlasTable atlasFromImage(vtkImageData* image, const std::string& source);

} // namespace gaitscope::views::atlas_detail
