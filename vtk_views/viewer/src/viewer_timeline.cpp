#include "gaitscope_viewer/viewer_timeline.h"

#include <algorithm>
#include <cmath>

#include "gaitscope/solver/walk.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;

namespace gaitscope::views {
WalkTimeline::WalkTimeline(const GaitModel& model, WalkLength length)
    : model_(model), length_(length), base_(model_), live_(model_) {
  base_.setEndless(true); // it only ever replays frames already made, or walks on from them
  live_.setEndless(endless());
  const int configured = expectedFrameCount(model_);
  frames_.reserve(static_cast<std::size_t>(configured));
  frames_.push_back(live_.current());
  // The configured walk (as simulateWalk makes it); an endless one goes on from there.
  while (endless() ? frameCount() < configured : !live_.finished())
    frames_.push_back(live_.advance());
}

int WalkTimeline::windowCapacity() const {
  return kWindowCycles * model_.framesPerCycle() + 1;
}

int WalkTimeline::extendPast(int frame) {
  if (!endless())
    return 0;
  const int perCycle = model_.framesPerCycle();
  if (frame + perCycle <= lastFrame())
    return 0;
  // On a copy, so that a lost reach leaves the timeline as it was.
  WalkSimulator simulator(live_);
  std::vector<FrameData> more;
  while (lastFrame() + static_cast<int>(more.size()) < frame + perCycle)
    for (int i = 0; i < perCycle; ++i)
      more.push_back(simulator.advance());
  frames_.insert(frames_.end(), more.begin(), more.end());
  live_ = std::move(simulator);
  return dropOldest();
}

int WalkTimeline::dropOldest() {
  const int excess = frameCount() - windowCapacity();
  if (excess <= 0)
    return 0;
  // Move the re-simulation's starting point forward over the dropped frames, giving it the
  // requests made there, so that it still reproduces every kept frame.
  std::size_t next = 0;
  for (int i = 0; i < excess; ++i) {
    for (; next < requests_.size() && requests_[next] == i; ++next)
      base_.requestReverse();
    base_.advance();
  }
  frames_.erase(frames_.begin(), frames_.begin() + excess);
  std::vector<int> kept;
  for (int r : requests_)
    if (r >= excess)
      kept.push_back(r - excess);
  requests_ = std::move(kept);
  return excess;
}

std::optional<int> WalkTimeline::reversalStartAfter(int after, int through) const {
  for (int s = std::max(after + 1, 1); s <= std::min(through, lastFrame()); ++s)
    if (!frames_[static_cast<std::size_t>(s)].walking() &&
        frames_[static_cast<std::size_t>(s - 1)].walking())
      return s;
  return std::nullopt;
}

namespace {

/// A request made during a stop or turn would be cleared by the simulator when the turn ends
/// (it resets its reverse flag then), and the rest at frame 0 ends in the first step: either
/// way the request is anchored at the last frame of the run outside the cycle, where it survives.
int anchorFor(std::span<const FrameData> frames, int frame) {
  int anchor = frame;
  while (!frames[static_cast<std::size_t>(anchor)].walking() &&
         anchor + 1 < static_cast<int>(frames.size()) &&
         !frames[static_cast<std::size_t>(anchor) + 1].walking())
    ++anchor;
  return anchor;
}

} // namespace

int WalkTimeline::committedDirection(int frame) const {
  frame = std::clamp(frame, 0, lastFrame());
  for (int j = frame; j <= lastFrame(); ++j)
    if (frames_[static_cast<std::size_t>(j)].walking())
      return frames_[static_cast<std::size_t>(j)].direction;
  return frames_[static_cast<std::size_t>(frame)].direction;
}

bool WalkTimeline::reversalPending(int frame) const {
  const int anchor = anchorFor(frames_, std::clamp(frame, 0, lastFrame()));
  return std::any_of(requests_.begin(), requests_.end(),
                     [&](int r) { return r <= anchor && !reversalStartAfter(r, anchor); });
}

WalkTimeline::Outcome WalkTimeline::walkToward(int frame, int direction) {
  const int anchor = anchorFor(frames_, std::clamp(frame, 0, lastFrame()));
  // Requests that still matter at the anchor: made before it and already turned into a stop.
  std::vector<int> wanted;
  bool droppedSome = false;
  for (int r : requests_) {
    if (r <= anchor && reversalStartAfter(r, anchor))
      wanted.push_back(r);
    else
      droppedSome = true; // pending (not begun) or in the future of the anchor
  }
  const int walkingNow = committedDirection(anchor);
  const bool reverse = direction != walkingNow;
  if (reverse)
    wanted.push_back(anchor);
  const bool atEnd = anchor == lastFrame();
  if (wanted == requests_ && !atEnd)
    return Outcome::Unchanged;
  // The future may also hold a reversal the configuration asked for (reverse_at_cycle): the
  // re-simulation replays it, as the core does.
  resimulate(anchor, wanted);
  if (reverse)
    return Outcome::Reversing;
  if (droppedSome)
    return Outcome::Cancelled;
  return Outcome::Extended;
}

void WalkTimeline::resimulate(int keepThrough, const std::vector<int>& requests) {
  WalkSimulator simulator(base_); // at frames_[0]
  simulator.setEndless(true);
  std::vector<FrameData> out;
  out.reserve(frames_.size() + static_cast<std::size_t>(model_.framesPerCycle()));
  out.push_back(simulator.current());

  std::size_t nextRequest = 0;
  bool unfulfilled = false; // a request has not started its stop yet
  auto produced = [&](int index) {
    if (index > 0 && !out.back().walking() && out[out.size() - 2].walking())
      unfulfilled = false;
    while (nextRequest < requests.size() && requests[nextRequest] == index) {
      simulator.requestReverse();
      unfulfilled = true;
      ++nextRequest;
    }
  };
  produced(0);
  for (int i = 1; i <= keepThrough; ++i) {
    out.push_back(simulator.advance());
    produced(i);
  }
  // Walk on: until every request has turned the figure, then to the end of a cycle at least
  // one configured walk (cycles × frames per cycle) after the kept frames; an endless walk
  // one cycle (it grows as it plays).
  const int walkOn = (endless() ? 1 : model_.parameters().cycles) * model_.framesPerCycle();
  for (int i = keepThrough + 1; static_cast<int>(out.size()) < kMaxFrames; ++i) {
    if (i - keepThrough > walkOn && !unfulfilled && out.back().cycleEnd)
      break;
    out.push_back(simulator.advance());
    produced(i);
  }
  // The replayed frames are the kept frames (the simulator is deterministic); keep the
  // originals so nothing already shown changes by a rounding.
  std::copy(frames_.begin(), frames_.begin() + keepThrough + 1, out.begin());
  frames_ = std::move(out);
  requests_ = requests;
  live_ = std::move(simulator);
}

std::vector<BandEntry> WalkTimeline::singularBandEntries(double threshold) const {
  return views::singularBandEntries(frames_, threshold);
}

std::optional<int> WalkTimeline::frameAtCyclePercent(int cycle, double percent) const {
  return views::frameAtCyclePercent(frames_, cycle, percent);
}

} // namespace gaitscope::views
