#include "gaitscope_views/frame_choice.h"

#include <cmath>

namespace gaitscope::views {

std::vector<BandEntry> singularBandEntries(std::span<const FrameData> frames, double threshold) {
  std::vector<BandEntry> entries;
  for (std::size_t i = 1; i < frames.size(); ++i)
    for (Side side : {Side::Right, Side::Left})
      if (frames[i].leg(side).absSinKnee < threshold &&
          !(frames[i - 1].leg(side).absSinKnee < threshold))
        entries.push_back({static_cast<int>(i), side});
  return entries;
}

std::optional<int> firstSingularEntryFrame(std::span<const FrameData> frames, double threshold) {
  for (const BandEntry& entry : singularBandEntries(frames, threshold))
    if (frames[static_cast<std::size_t>(entry.frame)].state != 0)
      return entry.frame;
  // No entry while walking: the first singular walking frame, if any.
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (frames[i].state != 0)
      for (const LegFrame& leg : frames[i].legs)
        if (leg.absSinKnee < threshold)
          return static_cast<int>(i);
  return std::nullopt;
}

std::optional<int> frameAtCyclePercent(std::span<const FrameData> frames, int cycle,
                                       double percent) {
  std::optional<int> best;
  double bestDistance = 0.0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const FrameData& f = frames[i];
    if (f.state == 0 || f.cycle != cycle)
      continue;
    const double distance = std::abs(f.cyclePercent - percent);
    if (!best || distance < bestDistance) {
      best = static_cast<int>(i);
      bestDistance = distance;
    }
  }
  return best;
}

std::optional<int> frameAtCyclePercent(std::span<const FrameData> frames, double percent) {
  for (const FrameData& f : frames)
    if (f.state != 0)
      return frameAtCyclePercent(frames, f.cycle, percent); // the first walking cycle
  return std::nullopt;
}

} // namespace gaitscope::views
