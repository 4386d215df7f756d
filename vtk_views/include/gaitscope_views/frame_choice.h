#pragma once
/// @file frame_choice.h
/// Picking an interesting frame of a walk (for `render`, demos and tests).

#include <optional>
#include <span>

#include "gaitscope/frame.h"

namespace gaitscope::views {

/// First frame (index) in which a knee is singular (|sin ζ| < threshold) while walking
/// (state ≠ 0); nullopt when there is none.
std::optional<int> firstSingularWalkingFrame(std::span<const FrameData> frames, double threshold);

/// The frame (index) of the first walking cycle whose cycle percent is closest to
/// `percent` (0–100); nullopt when the walk has no walking frame.
std::optional<int> frameAtCyclePercent(std::span<const FrameData> frames, double percent);

} // namespace gaitscope::views
