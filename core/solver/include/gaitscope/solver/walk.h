#pragma once
/// @file walk.h
/// The walk: a model variant's phases in turn (model_variant.h), with the rest, the stop and
/// the turn every variant shares. Frames are produced one at a time (for viewers and
/// streaming export) or all at once.

#include <functional>
#include <memory>
#include <stdexcept>
#include <vector>

#include "gaitscope/params/parameters.h"
#include "gaitscope/solver/frame.h"
#include "gaitscope/solver/gait_model.h"

namespace gaitscope::solver {

/// Thrown when a leg cannot reach its target during a run (instead of producing wild
/// angles). Validation makes this rare; the paper solver can still run into it.
class ReachLostError : public std::runtime_error {
public:
  ReachLostError(int frame, Side side, const std::string& what);
  int frame() const { return frame_; }
  Side side() const { return side_; }

private:
  int frame_;
  Side side_;
};

/// Steps the walk frame by frame through the model's phases (its variant's stepper moves the
/// legs). Frame 0 is the rest pose, outside the gait cycle.
class WalkSimulator {
public:
  explicit WalkSimulator(const solver::GaitModel& model);
  ~WalkSimulator();
  WalkSimulator(WalkSimulator&&) noexcept;
  WalkSimulator& operator=(WalkSimulator&&) noexcept;
  /// A copy continues exactly as the original would (the simulator is deterministic): a
  /// viewer keeps one at the start of its window to re-simulate the future from there.
  WalkSimulator(const WalkSimulator& other);
  WalkSimulator& operator=(const WalkSimulator& other);

  const solver::GaitModel& model() const;
  /// The current frame (frame 0 right after construction).
  const FrameData& current() const;
  /// True once the configured cycles (and turn) are done.
  bool finished() const;
  /// Computes and returns the next frame. Throws ReachLostError if a leg loses reach;
  /// throws std::logic_error when called after finished().
  const FrameData& advance();
  /// Asks the figure to stop, turn 180° in the world and walk the other way. Takes effect
  /// at the end of the next phase the model may stop after (the seed: State 3 or 6); then
  /// the swing foot is put down, the figure turns and walks again from the cycle's first
  /// phase. Walks until finished() counts the cycles.
  void requestReverse();
  /// Keep walking past the configured cycle count (for interactive viewing).
  void setEndless(bool endless);

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Total number of frames simulateWalk produces for a model (including frame 0):
/// GaitModel::expectedFrameCount().
int expectedFrameCount(const solver::GaitModel& model);

/// Runs the whole configured walk and returns every frame.
std::vector<FrameData> simulateWalk(const solver::GaitModel& model);
/// Runs the whole walk, handing each frame to `sink` as it is produced (flat memory).
void simulateWalk(const solver::GaitModel& model,
                  const std::function<void(const FrameData&)>& sink);

} // namespace gaitscope::solver
