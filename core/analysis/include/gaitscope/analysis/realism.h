#pragma once
/// @file realism.h
/// How human a walk looks: the model's sagittal angles over its normalised gait cycles
/// against normative data (Gait Variable Scores and a *sagittal* Gait Profile Score, after
/// Baker et al. 2009), plus the gait events. Streaming: frames come in one at a time, memory
/// holds the strides in progress.
///
/// Compared quantities (the model has an upright pelvis):
/// - thigh: the model's θ (thigh from the downward vertical, + when the knee is in front)
///   against the reference's hip flexion − anterior pelvic tilt; SD band: the hip flexion SD,
///   a stand-in;
/// - knee: the model's ζ against the reference's knee flexion.
/// GVS of a quantity and leg = RMS over the 51 samples (0, 2, …, 100 %) of (model − reference
/// mean) within one stride, averaged over the leg's complete strides; sagittal GPS = RMS of
/// the four GVS values. These are sagittal scores, not the published 9-angle GPS.

#include <array>
#include <limits>
#include <memory>
#include <numbers>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "gaitscope/analysis/gait_cycle.h"
#include "gaitscope/analysis/gait_events.h"
#include "gaitscope/analysis/normative.h"
#include "gaitscope/solver/frame.h"

namespace gaitscope::analysis {

inline constexpr double kNotAvailable = std::numeric_limits<double>::quiet_NaN();

/// Sagittal Gait Variable Scores and the sagittal Gait Profile Score, degrees. NaN when a leg
/// has no complete stride.
struct SagittalScores {
  std::array<double, 2> gvsThighDeg = {kNotAvailable, kNotAvailable}; ///< indexed by Side
  std::array<double, 2> gvsKneeDeg = {kNotAvailable, kNotAvailable};  ///< indexed by Side
  double gpsDeg = kNotAvailable; ///< RMS of the four GVS values
};

/// One curve over the normalised cycle, at 0, 1, …, 100 %.
using CycleCurve = std::array<double, kOutputCycleSamples>;

/// The model's cycles averaged over its complete strides, and the reference class, at 0, 1,
/// …, 100 % (the reference's odd percents by linear interpolation). Degrees; a leg without a
/// complete stride has NaN curves.
struct NormalisedCycle {
  std::array<CycleCurve, 2> thighDeg{}; ///< model θ, indexed by Side
  std::array<CycleCurve, 2> kneeDeg{};  ///< model ζ, indexed by Side
  CycleCurve referenceThighMeanDeg{};   ///< hip flexion − pelvic tilt
  CycleCurve referenceThighSdDeg{};     ///< hip flexion SD (stand-in)
  CycleCurve referenceKneeMeanDeg{};
  CycleCurve referenceKneeSdDeg{};
};

/// Everything the realism analysis says about a walk.
struct RealismReport {
  std::string referenceClass;        ///< the class compared against
  bool referenceClassByName = false; ///< true when the caller named it, false: chosen by speed
  double speedMetresPerSecond = 0.0;
  double dimensionlessSpeed = 0.0; ///< speed / sqrt(g · (u + L))
  double referenceDimensionlessSpeed = 0.0;
  double referenceFootOffPercent = kNotAvailable; ///< NaN when the data does not give it
  GaitEventSummary events;                        ///< strides, foot off, double support
  SagittalScores scores;
  /// The sagittal GPS against every class of the reference, in its order (for a search that
  /// compares classes); NaN without a complete stride of each leg.
  std::vector<double> gpsByClassDeg;
  double kneePeakSwingDeg = kNotAvailable;     ///< right leg: the averaged ζ's peak after foot off
  double kneePeakSwingPercent = kNotAvailable; ///< where it is, % of the cycle (0, 1, …, 100)
  NormalisedCycle cycle;

  int strides(solver::Side side) const { return events.legs[static_cast<int>(side)].strides; }
  /// Mean foot off (= stance), % of the leg's cycle; NaN without a complete stride.
  double footOffPercent(solver::Side side) const;
  /// Mean double support, % of a cycle, over both legs' strides; NaN without any stride.
  double doubleSupportPercent() const;
  /// True when both legs have at least one complete stride (every score is a number).
  bool complete() const {
    return strides(solver::Side::Right) > 0 && strides(solver::Side::Left) > 0;
  }
};

/// A normative reference prepared for scoring: per class, what every walk scored against it
/// reads (the means on the score grid, the reference curves of the normalised cycle),
/// computed once. Immutable; one is shared by many walks (atlas cells, searches) through
/// CheckOptions::preparedReference or a RealismAccumulator constructor.
class RealismReference {
public:
  /// Prepares `reference` (not copied; a shared_ptr that owns nothing lends one that outlives
  /// this). Throws std::invalid_argument when `reference` is null or has no classes.
  explicit RealismReference(std::shared_ptr<const NormativeReference> reference);

  const NormativeReference& normative() const { return *reference_; }

private:
  friend class RealismAccumulator;
  /// (thigh mean, knee mean) at 0, 2, …, 100 %, degrees: what a stride is scored against.
  using ScoreGrid = std::array<std::array<double, 2>, kScoreCycleSamples>;
  /// The reference curves of NormalisedCycle for one class.
  struct CycleCurves {
    CycleCurve thighMeanDeg, thighSdDeg, kneeMeanDeg, kneeSdDeg;
  };

  std::shared_ptr<const NormativeReference> reference_;
  std::vector<ScoreGrid> scoreGridByClass_;     ///< in the reference's class order
  std::vector<CycleCurves> cycleCurvesByClass_; ///< in the reference's class order
};

/// Feeds a walk frame by frame; report() scores it against any class of the reference.
class RealismAccumulator {
public:
  /// Scores against its own copy of `reference`. Throws std::invalid_argument when the
  /// reference has no classes.
  explicit RealismAccumulator(NormativeReference reference);
  /// Scores against a shared, immutable reference, without copying it (one accumulator per
  /// walk of many, e.g. atlas cells). A shared_ptr that owns nothing (the aliasing
  /// constructor with an empty owner) lends a reference that outlives the accumulator.
  /// Throws std::invalid_argument when `reference` is null or has no classes.
  explicit RealismAccumulator(std::shared_ptr<const NormativeReference> reference);
  /// Scores against a prepared reference, shared (or lent, as above) without preparing it
  /// again: the cheapest for many walks. Throws std::invalid_argument when it is null.
  explicit RealismAccumulator(std::shared_ptr<const RealismReference> reference);

  /// Feeds the next frame of the walk (frames in order, as WalkSimulator::advance() gives them).
  void add(const solver::FrameData& frame) {
    const auto events = detector_.add(frame);
    if (events.empty() && frame.walking()) {
      recordFrame(frame); // most frames: no stride ends (at a foot strike), starts or breaks
      return;
    }
    addEventFrame(frame, events);
  }
  /// The event detector, e.g. for the events and strides of the last add().
  const GaitEventDetector& events() const { return detector_; }
  const NormativeReference& reference() const { return reference_->normative(); }

  /// The scores of the strides seen so far. The reference class is `referenceClass` when not
  /// empty (UnknownReferenceClassError, listing the classes, when the data has no such class),
  /// else the class nearest to speedMetresPerSecond / sqrt(g · legLengthMetres). The speed is
  /// the walk's (GaitMetrics::speed); the leg length is u + L.
  RealismReport report(double speedMetresPerSecond, double legLengthMetres,
                       std::string_view referenceClass = {}) const;

private:
  /// One frame of the strides in progress: its time and both legs' (thigh, knee) angles,
  /// degrees, indexed by Side. Both legs in one record: one append per frame.
  struct FrameSample {
    double time;
    std::array<std::array<double, 2>, 2> anglesDeg;
  };
  struct LegRecord {
    bool recording = false; ///< inside a stride that the detector has open
    std::size_t start = 0;  ///< the stride's foot strike in frames_
    CycleCurve thighSumDeg{};
    CycleCurve kneeSumDeg{};
    std::vector<std::array<double, 2>> gvsSumsByClass; ///< Σ over strides of (thigh, knee) GVS
  };
  /// The frame's angles in degrees.
  static FrameSample sampleOf(const solver::FrameData& frame) {
    FrameSample sample{frame.time, {}};
    for (int s = 0; s < 2; ++s) {
      const solver::LegFrame& leg = frame.legs[s];
      sample.anglesDeg[s] = {leg.hipAngle * 180.0 / std::numbers::pi,
                             leg.kneeFlexion * 180.0 / std::numbers::pi};
    }
    return sample;
  }
  /// The frame belongs to every stride in progress (a stride ends with its closing strike).
  void recordFrame(const solver::FrameData& frame) {
    if (legs_[0].recording || legs_[1].recording) {
      frames_.push_back(sampleOf(frame));
    }
  }
  /// add() for a frame with gait events or outside the gait cycle.
  void addEventFrame(const solver::FrameData& frame, std::span<const GaitEvent> events);
  void finishStride(solver::Side side);

  std::shared_ptr<const RealismReference> reference_;
  GaitEventDetector detector_;
  std::array<LegRecord, 2> legs_;
  /// The frames since the earliest foot strike of a stride in progress, and some before it.
  std::vector<FrameSample> frames_;
};

/// The whole analysis of stored frames at once (see RealismAccumulator::report).
RealismReport computeRealism(const NormativeReference& reference,
                             std::span<const solver::FrameData> frames, double speedMetresPerSecond,
                             double legLengthMetres, std::string_view referenceClass = {});

/// A number of the report, by its stable key (JSON, tables, the atlas): declared once here.
struct RealismScalar {
  std::string_view key;         ///< e.g. "gvs_thigh_right_deg"
  std::string_view description; ///< a few words with the unit
  double (*value)(const RealismReport&);
  std::string_view unit;       ///< "deg", "%" or empty (dimensionless, counts)
  std::string_view label;      ///< row label of a text report (no unit)
  std::string_view textFormat; ///< printf conversion of the value in a text report
  bool count = false;          ///< a whole number (strides)
};
/// The report's numbers in output order: dimensionless_speed, gvs_thigh_right_deg,
/// gvs_knee_right_deg, gvs_thigh_left_deg, gvs_knee_left_deg, gps_sagittal_deg,
/// foot_off_percent_right, foot_off_percent_left, double_support_percent, knee_peak_swing_deg,
/// knee_peak_swing_percent, reference_foot_off_percent, strides_right, strides_left. The
/// reference class name is the string RealismReport::referenceClass (key "reference_class").
std::span<const RealismScalar> realismScalars();

/// Columns of normalised_cycle.csv, in order: cycle_percent, thigh_right_deg, knee_right_deg,
/// thigh_left_deg, knee_left_deg, reference_thigh_mean_deg, reference_thigh_sd_deg,
/// reference_knee_mean_deg, reference_knee_sd_deg.
std::span<const std::string_view> normalisedCycleColumns();
/// Header and 101 rows (0, 1, …, 100 %), each ending in '\n'; "." decimal point in every
/// locale, shortest round-trip numbers, an empty cell for a leg without a complete stride.
void writeNormalisedCycleCsv(std::ostream& out, const NormalisedCycle& cycle);

} // namespace gaitscope::analysis
