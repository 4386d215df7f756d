#pragma once
/// @file viewer_timeline.h
/// The frames the interactive viewer shows, and how they change when the person at the
/// keyboard asks the figure to turn around. No VTK: unit-testable on its own.

#include <optional>
#include <span>
#include <vector>

#include "gaitscope/params/parameters.h"
#include "gaitscope/solver/frame.h"
#include "gaitscope/solver/gait_model.h"
#include "gaitscope/solver/walk.h"
#include "gaitscope_views/frame_choice.h"

namespace gaitscope::views {

/// How long the viewer's walk is.
enum class WalkLength {
  ConfiguredCycles, ///< the configured walk (`cycles`), then it stops
  Endless,          ///< walks on for ever; only a moving window of the last cycles is kept
};

/// The walk on display: starts as the configured walk (simulateWalk) and grows when the
/// viewer asks for a reversal or for more walking. A reversal is re-simulated: a copy of
/// the simulator at the first kept frame replays the recorded reverse requests up to the
/// frame where the new request is made, so every frame up to that one is kept exactly and
/// only the future changes. The core takes a reverse request at the end of the next phase the
/// model may stop after (the seed: State 3 or 6), then stops, turns 180° in place and walks
/// the other way. Cycles are the model's (GaitModel::framesPerCycle(), FrameData::cycleEnd).
///
/// An endless timeline grows a cycle at a time as playback nears its end (extendPast) and
/// drops its oldest frames beyond kWindowCycles cycles, so its memory stays bounded however
/// long it walks. Indices are into frames() (the window); FrameData::frame stays the frame
/// number since the start.
class WalkTimeline {
public:
  /// Hard cap on the frames kept, so repeated "walk on" requests cannot exhaust memory.
  static constexpr int kMaxFrames = 200000;
  /// Cycles an endless timeline keeps (its window); older frames are dropped.
  static constexpr int kWindowCycles = 10;

  /// Runs the configured walk. Throws ReachLostError like simulateWalk.
  explicit WalkTimeline(const solver::GaitModel& model,
                        WalkLength length = WalkLength::ConfiguredCycles);

  const solver::GaitModel& model() const { return model_; }
  WalkLength length() const { return length_; }
  bool endless() const { return length_ == WalkLength::Endless; }
  std::span<const solver::FrameData> frames() const { return frames_; }
  int frameCount() const { return static_cast<int>(frames_.size()); }
  int lastFrame() const { return frameCount() - 1; }
  /// Frame number (FrameData::frame) of frames()[0]: 0 until an endless walk drops frames.
  int firstFrameNumber() const { return frames_.front().frame; }
  /// The most frames an endless timeline keeps (kWindowCycles cycles).
  int windowCapacity() const;
  /// Frames (indices) after which a reverse request was given to the simulator, sorted.
  const std::vector<int>& reverseRequests() const { return requests_; }

  /// Endless: appends whole cycles until the walk reaches past index `frame` by at least a
  /// cycle, then drops the oldest frames beyond the window. Returns how many frames were
  /// dropped from the front: every index moves down by that many. The configured walk
  /// never grows here (returns 0). Throws ReachLostError (the timeline is then unchanged).
  int extendPast(int frame);

  /// The direction (+1 toward +x, −1 toward −x) the figure walks in at `frame`, or, during a
  /// stop or turn (outside the cycle), the direction it will walk in once it starts again. Requests
  /// whose reversal has not begun by `frame` are not counted.
  int committedDirection(int frame) const;
  /// True when a reverse request made at or before `frame` has not begun its stop yet.
  bool reversalPending(int frame) const;

  /// What changed after walkToward().
  enum class Outcome {
    Unchanged, ///< already walking that way (and nothing to extend)
    Reversing, ///< a reversal was requested at the frame; the future was re-simulated
    Cancelled, ///< a pending reversal (not begun yet) was dropped
    Extended,  ///< at the last frame: more walking in the same direction was appended
  };
  /// "From `frame` on, walk toward `direction` (+1/−1)." Keeps frames 0..frame, drops any
  /// future that contradicts the request and re-simulates. At the last frame, walking on in
  /// the same direction appends the configured number of cycles. Throws ReachLostError if
  /// the re-simulation loses reach (the timeline is then unchanged).
  Outcome walkToward(int frame, int direction);

  /// Entries of a knee into the band |sin ζ| < threshold (see singularBandEntries).
  std::vector<BandEntry> singularBandEntries(double threshold) const;

  /// The frame of `cycle` whose cycle percent is closest to `percent` (walking frames only);
  /// nullopt when the cycle is not in the timeline.
  std::optional<int> frameAtCyclePercent(int cycle, double percent) const;

private:
  /// Frames 0..keepThrough stay; then the simulator runs with `requests` until every request
  /// has turned the figure and at least one configured walk's worth of cycles follows (an
  /// endless walk: one cycle; extendPast adds more).
  void resimulate(int keepThrough, const std::vector<int>& requests);
  /// First frame s in (after, through] where a stop begins (the first frame outside the
  /// cycle right after walking).
  std::optional<int> reversalStartAfter(int after, int through) const;
  /// Endless: drops the frames beyond the window from the front; returns how many.
  int dropOldest();

  solver::GaitModel model_;
  WalkLength length_;
  /// The simulator at frames_[0], before the requests made at index 0: re-simulation starts
  /// from a copy of it.
  solver::WalkSimulator base_;
  /// The simulator at frames_.back(), every request applied: an endless walk grows from it.
  solver::WalkSimulator live_;
  std::vector<solver::FrameData> frames_;
  std::vector<int> requests_;
};

} // namespace gaitscope::views
