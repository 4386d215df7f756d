#pragma once
/// @file band_time.h
/// Where a walk spends its time in the singular band (|sin ζ| below the threshold): per leg
/// and per state of the walking cycle (States 1–6), seconds per walking cycle, counted as
/// check counts singular_time_per_cycle_s (walking frames only), so the six states add up to
/// it.

#include <array>
#include <cstdint>

#include "gaitscope/solver/frame.h"

namespace gaitscope::analysis {

/// The states of a walking cycle (1–6, as in the paper).
inline constexpr int kWalkingStates = 6;

/// Seconds in the band per walking cycle, [side][state − 1].
using BandTimeByState = std::array<std::array<double, kWalkingStates>, 2>;

/// Counts the singular frames of each leg per state, one frame at a time (constant memory).
class BandTimeAccumulator {
public:
  explicit BandTimeAccumulator(double timeStepSeconds) : timeStep_(timeStepSeconds) {}
  /// Adds the next frame of the walk (frames outside States 1–6 are not counted).
  void add(const solver::FrameData& frame) {
    if (frame.state < 1 || frame.state > kWalkingStates)
      return;
    for (int side = 0; side < 2; ++side)
      frames_[side][frame.state - 1] += frame.legs[side].singular ? 1 : 0;
  }
  /// The time per cycle over `cycles` completed cycles (GaitMetrics::cycles); zeros for none.
  BandTimeByState perCycle(int cycles) const {
    BandTimeByState out{};
    if (cycles <= 0)
      return out;
    for (int side = 0; side < 2; ++side)
      for (int state = 0; state < kWalkingStates; ++state)
        out[side][state] = static_cast<double>(frames_[side][state]) * timeStep_ / cycles;
    return out;
  }

private:
  double timeStep_;
  std::array<std::array<std::int64_t, kWalkingStates>, 2> frames_{};
};

} // namespace gaitscope::analysis
