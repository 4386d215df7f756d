#pragma once
/// @file frame_choice.h
/// Picking an interesting frame of a walk (for `render`, demos and tests).

#include <optional>
#include <span>
#include <vector>

#include "gaitscope/frame.h"

namespace gaitscope::views {

/// A knee entering the singular band: singular at `frame`, not at `frame` − 1.
struct BandEntry {
  int frame = 0;
  Side side = Side::Right;
};

/// Every entry of either knee into the band |sin ζ| < threshold, ascending (ties: right
/// first). The threshold is the caller's, not necessarily the one the frames were solved with.
std::vector<BandEntry> singularBandEntries(std::span<const FrameData> frames, double threshold);

/// First frame (index) in which a knee enters the singular band (|sin ζ| < threshold, and
/// not on the frame before) while walking (state ≠ 0): the moment a straightening knee goes
/// singular while the other leg is elsewhere. Falls back to the first singular walking
/// frame when no knee ever enters the band; nullopt when no knee is ever singular.
std::optional<int> firstSingularEntryFrame(std::span<const FrameData> frames, double threshold);

/// The frame (index) of the first walking cycle whose cycle percent is closest to
/// `percent` (0–100); nullopt when the walk has no walking frame.
std::optional<int> frameAtCyclePercent(std::span<const FrameData> frames, double percent);

/// The walking frame (index) of `cycle` whose cycle percent is closest to `percent`;
/// nullopt when that cycle has no walking frame.
std::optional<int> frameAtCyclePercent(std::span<const FrameData> frames, int cycle,
                                       double percent);

} // namespace gaitscope::views
