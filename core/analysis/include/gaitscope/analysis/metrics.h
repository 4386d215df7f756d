#pragma once
/// @file metrics.h
/// Quality metrics of a computed walk (metres, seconds, degrees where named), computed
/// frame by frame in constant memory.

#include <array>
#include <cstdint>
#include <span>

#include "gaitscope/params/parameters.h"
#include "gaitscope/solver/frame.h"
#include "gaitscope/solver/gait_model.h"

namespace gaitscope::analysis {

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
  std::int64_t frames = 0;        ///< frames measured (64-bit: long walks exceed 2^31)
  int cycles = 0;
  /// True when slip, penetration and landing float are within the limits above.
  bool meetsLimits() const;
};

/// Computes GaitMetrics one frame at a time, in constant memory (no frame is kept), so a
/// walk of any length can be measured while it is produced. Feed every frame of a run in
/// order, frame 0 first; result() describes the frames added so far.
class MetricsAccumulator {
public:
  explicit MetricsAccumulator(const solver::GaitModel& model);

  /// Adds the next frame of the run. No allocation; a few comparisons and at most two
  /// square roots per frame.
  void add(const solver::FrameData& frame);
  /// The metrics of the frames added so far (a stance still going counts toward the slip).
  GaitMetrics result() const;

private:
  /// What one leg needs from the previous frame, and its running sums.
  struct LegTrack {
    double footX = 0.0, footZ = 0.0; ///< previous horizontal foot position, metres
    double kneeFlexion = 0.0;        ///< previous ζ, radians
    bool stance = false;             ///< previous frame's stance flag
    bool singular = false;           ///< previous frame's singular flag
    double slip = 0.0;               ///< Σ|Δx| of the stance going on
    double maxKneeStepInBand = 0.0;  ///< max per-frame |Δζ| inside the band so far, radians
    double maxKneeStepOutBand = 0.0; ///< max per-frame |Δζ| outside it so far, radians
    std::int64_t bandEntries = 0;    ///< walking entries into the singular band
    std::int64_t bandFrames = 0;     ///< walking frames inside the band
  };

  /// add() for a leg whose foot lifts or lands (after the first frame).
  void addContactChange(int side, const solver::FrameData& frame);

  double timeStep_;
  double stepLength_;
  int framesPerCycle_;
  GaitMetrics metrics_; ///< maxima and counts so far; per-cycle and speed fields in result()
  std::array<LegTrack, 2> tracks_{};
  double pelvisX_ = 0.0, pelvisZ_ = 0.0; ///< previous horizontal pelvis position, metres
  std::int64_t walkingFrames_ = 0;       ///< frames after frame 0 inside the gait cycle
  double walkedDistance_ = 0.0;          ///< pelvis path over those frames, metres
};

/// Computes the metrics of frames produced by simulateWalk for `model` (the frames in
/// order, through a MetricsAccumulator).
GaitMetrics computeMetrics(const solver::GaitModel& model,
                           std::span<const solver::FrameData> frames);

} // namespace gaitscope::analysis
