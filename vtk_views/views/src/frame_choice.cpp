#include "gaitscope_views/frame_choice.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "gaitscope/solver/walk.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;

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
    if (frames[static_cast<std::size_t>(entry.frame)].walking())
      return entry.frame;
  // No entry while walking: the first singular walking frame, if any.
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (frames[i].walking())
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
    if (!f.walking() || f.cycle != cycle)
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
    if (f.walking())
      return frameAtCyclePercent(frames, f.cycle, percent); // the first walking cycle
  return std::nullopt;
}

namespace {

bool anyLegSingular(const FrameData& frame, double threshold) {
  for (const LegFrame& leg : frame.legs)
    if (leg.absSinKnee < threshold)
      return true;
  return false;
}

} // namespace

std::optional<int> firstSingularEntryFrame(const GaitModel& model, double threshold) {
  WalkSimulator walk(model);
  FrameData previous = walk.current();
  std::optional<int> firstSingularWalking;
  if (previous.walking() && anyLegSingular(previous, threshold))
    firstSingularWalking = 0;
  for (int index = 1; !walk.finished(); ++index) {
    const FrameData& frame = walk.advance();
    if (frame.walking()) {
      for (Side side : {Side::Right, Side::Left})
        if (frame.leg(side).absSinKnee < threshold && !(previous.leg(side).absSinKnee < threshold))
          return index;
      if (!firstSingularWalking && anyLegSingular(frame, threshold))
        firstSingularWalking = index;
    }
    previous = frame;
  }
  return firstSingularWalking;
}

std::optional<int> frameAtCyclePercent(const GaitModel& model, double percent) {
  WalkSimulator walk(model);
  std::optional<int> cycle, best;
  double bestDistance = 0.0;
  for (int index = 0;; ++index) {
    const FrameData& frame = index == 0 ? walk.current() : walk.advance();
    if (frame.walking()) {
      if (!cycle)
        cycle = frame.cycle; // the first walking cycle
      if (frame.cycle > *cycle)
        break; // cycles only grow: the first one is over
      const double distance = std::abs(frame.cyclePercent - percent);
      if (!best || distance < bestDistance) {
        best = index;
        bestDistance = distance;
      }
    }
    if (walk.finished())
      break;
  }
  return best;
}

int chartCycleAt(std::span<const FrameData> frames, int index) {
  const auto at = static_cast<std::size_t>(index);
  if (frames[at].walking())
    return frames[at].cycle;
  for (std::size_t i = at; i < frames.size(); ++i)
    if (frames[i].walking())
      return frames[i].cycle;
  for (std::size_t i = at + 1; i-- > 0;)
    if (frames[i].walking())
      return frames[i].cycle;
  return 0;
}

std::vector<FrameData> framesForPicture(const GaitModel& model, int lastShown) {
  const int total = expectedFrameCount(model);
  if (lastShown < 0 || lastShown >= total)
    throw std::out_of_range("frame " + std::to_string(lastShown) + " is not in 0.." +
                            std::to_string(total - 1));
  WalkSimulator walk(model);
  std::vector<FrameData> frames{walk.current()};
  const auto next = [&] {
    if (walk.finished())
      return false;
    frames.push_back(walk.advance());
    return true;
  };
  while (static_cast<int>(frames.size()) <= lastShown && next()) {
  }
  if (static_cast<int>(frames.size()) <= lastShown)
    throw std::out_of_range("the walk ended before frame " + std::to_string(lastShown));
  // The chart's cycle: the shown frame's own, else the next walking frame's.
  std::optional<int> cycle;
  if (frames.back().walking())
    cycle = frames.back().cycle;
  while (!cycle && next())
    if (frames.back().walking())
      cycle = frames.back().cycle;
  // No walking after it: the chart shows an earlier cycle, all of which is already here.
  std::size_t keep = static_cast<std::size_t>(lastShown) + 1;
  if (cycle) {
    // On to the end of that cycle (cycles only grow), keeping nothing after its last frame.
    for (std::size_t i = keep; i < frames.size(); ++i)
      if (frames[i].walking() && frames[i].cycle == *cycle)
        keep = i + 1;
    while (next()) {
      const FrameData& frame = frames.back();
      if (frame.walking() && frame.cycle > *cycle)
        break;
      if (frame.walking())
        keep = frames.size();
    }
  }
  frames.resize(keep);
  return frames;
}

} // namespace gaitscope::views
