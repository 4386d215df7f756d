#pragma once
/// @file viewer_timeline.h
/// The frames the interactive viewer shows, and how they change when the person at the
/// keyboard asks the figure to turn around. No VTK: unit-testable on its own.

#include <optional>
#include <span>
#include <vector>

#include "gaitscope/frame.h"
#include "gaitscope/parameters.h"
#include "gaitscope_views/frame_choice.h"

namespace gaitscope::views {

/// The walk on display: starts as the configured walk (simulateWalk) and grows when the
/// viewer asks for a reversal or for more walking. A reversal is re-simulated: a fresh
/// WalkSimulator (endless) replays the recorded reverse requests up to the frame where the
/// new request is made, so every frame up to that one is kept exactly and only the future
/// changes. The core takes a reverse request at the next double stance (end of State 3 or 6),
/// then stops (State 0), turns 180° in place and walks the other way.
class WalkTimeline {
public:
  /// Hard cap on the frames kept, so repeated "walk on" requests cannot exhaust memory.
  static constexpr int kMaxFrames = 200000;

  /// Runs the configured walk. Throws ReachLostError like simulateWalk.
  explicit WalkTimeline(const GaitModel& model);

  const GaitModel& model() const { return model_; }
  std::span<const FrameData> frames() const { return frames_; }
  int frameCount() const { return static_cast<int>(frames_.size()); }
  int lastFrame() const { return frameCount() - 1; }
  /// Frames (indices) after which a reverse request was given to the simulator, sorted.
  const std::vector<int>& reverseRequests() const { return requests_; }

  /// The direction (+1 toward +x, −1 toward −x) the figure walks in at `frame`, or, during a
  /// stop or turn (State 0), the direction it will walk in once it starts again. Requests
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
  /// has turned the figure and at least one configured walk's worth of cycles follows.
  void resimulate(int keepThrough, const std::vector<int>& requests);
  /// First frame s in (after, through] where a stop begins (State 0 right after walking).
  std::optional<int> reversalStartAfter(int after, int through) const;

  GaitModel model_;
  std::vector<FrameData> frames_;
  std::vector<int> requests_;
};

} // namespace gaitscope::views
