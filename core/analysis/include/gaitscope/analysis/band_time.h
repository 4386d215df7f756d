#pragma once
/// @file band_time.h
/// Where a walk spends its time in the singular band (|sin ζ| below the threshold): per leg
/// and per phase of the model's gait cycle (GaitModel::cycle(): the seed's States 1–6 of the
/// paper, another variant's own phases), seconds per walking cycle, counted as check counts
/// singular_time_per_cycle_s (walking frames only), so the phases add up to it.

#include <array>
#include <cstdint>
#include <vector>

#include "gaitscope/solver/cycle_phases.h"
#include "gaitscope/solver/frame.h"

namespace gaitscope::analysis {

/// Seconds in the band per walking cycle, [side][phase index] (index 0 is the cycle's first
/// phase, CyclePhases::phases() order).
using BandTimeByPhase = std::array<std::vector<double>, 2>;

/// Counts the singular frames of each leg per phase of the cycle, one frame at a time
/// (memory: one counter per leg and phase).
class BandTimeAccumulator {
public:
  /// `cycle` (the model's, GaitModel::cycle()) must outlive the accumulator.
  BandTimeAccumulator(const solver::CyclePhases& cycle, double timeStepSeconds);
  /// Adds the next frame of the walk (frames outside the cycle, not walking, are not counted).
  void add(const solver::FrameData& frame);
  /// The time per cycle over `cycles` completed cycles (GaitMetrics::cycles); zeros for none.
  BandTimeByPhase perCycle(int cycles) const;

private:
  const solver::CyclePhases* cycle_;
  double timeStep_;
  std::array<std::vector<std::int64_t>, 2> frames_;
};

} // namespace gaitscope::analysis
