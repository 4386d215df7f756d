#pragma once
// Evaluating the cells of one piece of an atlas on several threads (oneTBB).

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "gaitscope/sweep/atlas.h"
#include "gaitscope/sweep/atlas_cell.h"

namespace gaitscope::views::atlas_detail {

/// A box of grid points: {x0, x1, y0, y1, z0, z1}, inclusive; empty when x1 < x0.
using Extent = std::array<int, 6>;

std::int64_t pointCount(const Extent& extent);
/// The whole grid's extent.
Extent wholeExtent(const sweep::AtlasGrid& grid);
/// Global cell number of the local-th point of `extent` (x fastest).
std::int64_t cellOf(const sweep::AtlasGrid& grid, const Extent& extent, std::int64_t local);

/// The cells of one extent with their values (cell-major, atlasValueColumns() per cell)
/// and texts, in the extent's x-fastest order.
struct AtlasPiece {
  Extent extent{0, -1, 0, -1, 0, -1};
  std::vector<double> values;
  std::vector<sweep::AtlasCellText> texts;
  int threads = 0; ///< threads that evaluated its cells (computePiece)
};

/// Evaluates every cell of `extent` with up to `threads` threads (at most the cores oneTBB
/// may use), each as check does with `check`.
/// `progress` (may be empty) is called with (done, total) at most every 50 ms from one thread at a
/// time, and at the end. Each cell's result depends on its parameters only, never on the
/// scheduling.
AtlasPiece computePiece(const sweep::AtlasGrid& grid, const Extent& extent, int threads,
                        const std::function<void(std::int64_t, std::int64_t)>& progress,
                        const analysis::CheckOptions& check = {});

} // namespace gaitscope::views::atlas_detail
