#pragma once
/// @file frame_choice.h
/// Picking an interesting frame of a walk (for `render`, demos and tests), and the frames a
/// picture of it needs. The overloads taking a GaitModel run the walk only as far as they
/// must and keep no more frames than they return, so their memory does not grow with
/// `cycles`; each returns what its overload on the whole walk's frames returns.

#include <optional>
#include <span>
#include <vector>

#include "gaitscope/params/parameters.h"
#include "gaitscope/solver/frame.h"
#include "gaitscope/solver/gait_model.h"

namespace gaitscope::views {

/// A knee entering the singular band: singular at `frame`, not at `frame` − 1.
struct BandEntry {
  int frame = 0;
  solver::Side side = solver::Side::Right;
};

/// Every entry of either knee into the band |sin ζ| < threshold, ascending (ties: right
/// first). The threshold is the caller's, not necessarily the one the frames were solved with.
std::vector<BandEntry> singularBandEntries(std::span<const solver::FrameData> frames,
                                           double threshold);

/// First frame (index) in which a knee enters the singular band (|sin ζ| < threshold, and
/// not on the frame before) while walking (FrameData::walking()): the moment a straightening knee
/// goes singular while the other leg is elsewhere. Falls back to the first singular walking frame
/// when no knee ever enters the band; nullopt when no knee is ever singular.
std::optional<int> firstSingularEntryFrame(std::span<const solver::FrameData> frames,
                                           double threshold);

/// The frame (index) of the first walking cycle whose cycle percent is closest to
/// `percent` (0–100); nullopt when the walk has no walking frame.
std::optional<int> frameAtCyclePercent(std::span<const solver::FrameData> frames, double percent);

/// The walking frame (index) of `cycle` whose cycle percent is closest to `percent`;
/// nullopt when that cycle has no walking frame.
std::optional<int> frameAtCyclePercent(std::span<const solver::FrameData> frames, int cycle,
                                       double percent);

/// firstSingularEntryFrame of the model's whole walk, running it only up to that frame (or
/// to the end when no knee enters the band while walking). Throws ReachLostError.
std::optional<int> firstSingularEntryFrame(const solver::GaitModel& model, double threshold);

/// frameAtCyclePercent of the model's whole walk, running it only through its first walking
/// cycle. Throws ReachLostError.
std::optional<int> frameAtCyclePercent(const solver::GaitModel& model, double percent);

/// The cycle the gait chart shows at frame `index`: the frame's own cycle while walking; in
/// a stop, turn or rest the next walking frame's cycle, or the previous one's when the walk does
/// not walk again; 0 when it never walks.
int chartCycleAt(std::span<const solver::FrameData> frames, int index);

/// The frames every view needs to draw frames 0..`lastShown` exactly as it would with the
/// whole walk's frames up to there: frame 0 through `lastShown`, and on through the last
/// walking frame of the chart's cycle at `lastShown` (chartCycleAt), which the chart plots
/// whole. Nothing later is computed. Throws std::out_of_range when `lastShown` is not a
/// frame of the walk (0 … expectedFrameCount(model) − 1), ReachLostError when a leg loses
/// reach before.
std::vector<solver::FrameData> framesForPicture(const solver::GaitModel& model, int lastShown);

} // namespace gaitscope::views
