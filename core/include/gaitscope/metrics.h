#pragma once
/// @file metrics.h
/// Quality metrics of a computed walk (metres, seconds, degrees where named).

#include <array>
#include <span>

#include "gaitscope/frame.h"
#include "gaitscope/parameters.h"

namespace gaitscope {

/// Limits a walk must meet for `gaitscope check` to pass.
inline constexpr double kMaxStanceSlip = 1e-6;        ///< metres per stance
inline constexpr double kMaxGroundPenetration = 1e-6; ///< metres below y = 0
inline constexpr double kMaxLandingFloat = 1e-6;      ///< metres above y = 0 at landing

/// Per-leg numbers.
struct LegMetrics {
  double maxStanceSlip = 0.0;           ///< largest per-stance Σ|Δx| (horizontal, metres)
  double maxPenetration = 0.0;          ///< deepest foot below the ground, metres (≥ 0)
  double maxLandingFloat = 0.0;         ///< largest |y| of the foot at a landing frame, metres
  double maxLandingError = 0.0;         ///< largest |landing − target| along the heading, metres
  double maxKneeStepInBandDeg = 0.0;    ///< max per-frame |Δζ| inside the singular band
  double maxKneeStepOutBandDeg = 0.0;   ///< max per-frame |Δζ| outside it
  double singularEntriesPerCycle = 0.0; ///< entries into the band per walking cycle
  double singularTimePerCycle = 0.0;    ///< seconds in the band per walking cycle
  int stances = 0;                      ///< completed stances measured
  int landings = 0;
};

struct GaitMetrics {
  std::array<LegMetrics, 2> legs; ///< indexed by Side
  double maxIkResidual = 0.0;     ///< metres
  double strideLength = 0.0;      ///< metres per cycle (two steps)
  double cadence = 0.0;           ///< steps per minute
  double speed = 0.0;             ///< metres per second over the walking frames
  double cycleDuration = 0.0;     ///< seconds
  int frames = 0;
  int cycles = 0;
  /// True when slip, penetration and landing float are within the limits above.
  bool meetsLimits() const;
};

/// Computes the metrics of frames produced by simulateWalk for `model`.
GaitMetrics computeMetrics(const GaitModel& model, std::span<const FrameData> frames);

} // namespace gaitscope
