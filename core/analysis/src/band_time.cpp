// Band time per leg and phase (band_time.h): the phase of each frame from the model's cycle.
#include "gaitscope/analysis/band_time.h"

#include <cstddef>

using namespace gaitscope::solver;

namespace gaitscope::analysis {

BandTimeAccumulator::BandTimeAccumulator(const CyclePhases& cycle, double timeStepSeconds)
    : cycle_(&cycle), timeStep_(timeStepSeconds) {
  for (auto& counts : frames_)
    counts.assign(static_cast<std::size_t>(cycle.count()), 0);
}

void BandTimeAccumulator::add(const FrameData& frame) {
  const GaitPhase* phase = cycle_->phaseOf(frame);
  if (!phase)
    return;
  const auto index = static_cast<std::size_t>(phase - cycle_->phases().data());
  for (int side = 0; side < 2; ++side)
    frames_[side][index] += frame.legs[side].singular ? 1 : 0;
}

BandTimeByPhase BandTimeAccumulator::perCycle(int cycles) const {
  BandTimeByPhase out;
  for (int side = 0; side < 2; ++side) {
    out[side].assign(frames_[side].size(), 0.0);
    if (cycles <= 0)
      continue;
    for (std::size_t phase = 0; phase < frames_[side].size(); ++phase)
      out[side][phase] = static_cast<double>(frames_[side][phase]) * timeStep_ / cycles;
  }
  return out;
}

} // namespace gaitscope::analysis
