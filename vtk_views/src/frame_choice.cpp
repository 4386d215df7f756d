#include "gaitscope_views/frame_choice.h"

#include <cmath>

namespace gaitscope::views {

std::optional<int> firstSingularEntryFrame(std::span<const FrameData> frames, double threshold) {
  std::optional<int> firstSingular;
  for (std::size_t i = 1; i < frames.size(); ++i) {
    const FrameData& f = frames[i];
    if (f.state == 0)
      continue;
    for (int side = 0; side < 2; ++side) {
      const bool now = f.legs[side].absSinKnee < threshold;
      if (now && !firstSingular)
        firstSingular = static_cast<int>(i);
      if (now && !(frames[i - 1].legs[side].absSinKnee < threshold))
        return static_cast<int>(i);
    }
  }
  return firstSingular;
}

std::optional<int> frameAtCyclePercent(std::span<const FrameData> frames, double percent) {
  std::optional<int> best;
  std::optional<int> firstCycle;
  double bestDistance = 0.0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const FrameData& f = frames[i];
    if (f.state == 0)
      continue;
    if (!firstCycle)
      firstCycle = f.cycle;
    if (f.cycle != *firstCycle)
      break;
    const double distance = std::abs(f.cyclePercent - percent);
    if (!best || distance < bestDistance) {
      best = static_cast<int>(i);
      bestDistance = distance;
    }
  }
  return best;
}

} // namespace gaitscope::views
