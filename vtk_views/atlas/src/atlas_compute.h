#pragma once
// The atlas's cells are computed by the sweep library (gaitscope/sweep/atlas_compute.h);
// these names keep the files, datasets and MPI split of this module reading as before.

#include "gaitscope/sweep/atlas_compute.h"

namespace gaitscope::views::atlas_detail {

using sweep::AtlasPiece;
using sweep::cellOf;
using sweep::computePiece;
using sweep::Extent;
using sweep::pointCount;
using sweep::wholeExtent;

} // namespace gaitscope::views::atlas_detail
