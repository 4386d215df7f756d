// Sagittal scores of a walk against normative data, one stride per leg in memory.
#include "gaitscope/analysis/realism.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>
#include <stdexcept>

using namespace gaitscope::solver;

namespace gaitscope::analysis {

static_assert(kScoreCycleSamples == kNormativeSamples,
              "scores are computed on the normative data's own grid");

namespace {

/// (thigh, knee), degrees.
using AnglePair = std::array<double, 2>;
/// A stride's angles at 0, 1, …, 100 %.
using StrideCurve = std::array<AnglePair, kOutputCycleSamples>;
/// A class's mean angles at 0, 2, …, 100 %.
using ScoreReference = std::array<AnglePair, kScoreCycleSamples>;

/// Output sample indices 0, 1, …, 100 as numbers, so that the times below vectorise.
constexpr std::array<double, kOutputCycleSamples> kOutputIndices = [] {
  std::array<double, kOutputCycleSamples> indices{};
  for (std::size_t k = 0; k < kOutputCycleSamples; ++k) {
    indices[k] = static_cast<double>(k);
  }
  return indices;
}();

/// Frames reserved for the strides in progress, so that a walk's first strides do not grow
/// the buffer step by step (a stride and a half of the default walk is about 165 frames;
/// longer strides grow it).
constexpr std::size_t kReservedFrameSamples = 384;

/// Both sums of squared differences (thigh, knee) over the score grid, the model given on
/// the output grid (0, 1, …, 100 %) of which the score grid is every second sample. Each
/// sum runs k = 0, 1, …, 50 like a sum of its own; side by side they vectorise.
AnglePair sumsOfSquares(const StrideCurve& model101, const ScoreReference& reference) {
  AnglePair sums = {0.0, 0.0};
  // Unrolled (51 = 3 · 17) to spend fewer instructions on the loop than on the sums; each sum
  // still adds its terms in the order of k.
#pragma GCC unroll 3
  for (std::size_t k = 0; k < kScoreCycleSamples; ++k) {
    for (std::size_t angle = 0; angle < 2; ++angle) {
      const double difference = model101[2 * k][angle] - reference[k][angle];
      sums[angle] += difference * difference;
    }
  }
  return sums;
}

CycleCurve meanOf(const CycleCurve& sum, int count) {
  CycleCurve mean;
  if (count <= 0) {
    mean.fill(kNotAvailable);
  } else if (std::has_single_bit(static_cast<unsigned>(count))) {
    // 1/count is exact, so sum·(1/count) is the correctly rounded sum/count: the same bits
    // as the division, for the usual one, two or four strides, without a division.
    const double reciprocal = 1.0 / count;
    for (std::size_t k = 0; k < kOutputCycleSamples; ++k) {
      mean[k] = sum[k] * reciprocal;
    }
  } else {
    for (std::size_t k = 0; k < kOutputCycleSamples; ++k) {
      mean[k] = sum[k] / count;
    }
  }
  return mean;
}

/// Both angles of one stride at 0, 1, …, 100 %: the same interpolation, in the same
/// expressions, as resampleCycle (so the same bits), without its checks (the detector gives
/// increasing times), sharing each output's time and fraction between the angles, and in
/// passes whose divisions do not wait for each other (the compiler pairs them).
template <typename Sample>
void resampleStride(std::span<const Sample> samples, std::size_t side, StrideCurve& curve) {
  const double start = samples.front().time;
  const double duration = samples.back().time - start;
  constexpr std::size_t last = kOutputCycleSamples - 1;
  // Each written before it is read.
  std::array<double, last> fromStart; // the output's time, then its time from `a` below
  std::array<double, last> fraction;  // the segment's duration, then the fraction
  std::array<std::size_t, last> segments;
  for (std::size_t k = 0; k < last; ++k) {
    fromStart[k] = start + duration * kOutputIndices[k] / static_cast<double>(last);
  }
  // The last segment whose start is at or before the output's time. The output times do
  // not decrease (start + duration·k/100 rounds monotonically in k), so each search goes on
  // from the previous output's segment: one pass over the stride for all outputs.
  const std::size_t lastSegment = samples.size() - 2;
  std::size_t segment = 0;
  for (std::size_t k = 0; k < last; ++k) {
    const double time = fromStart[k];
    while (segment < lastSegment && samples[segment + 1].time <= time) {
      ++segment;
    }
    segments[k] = segment;
    fromStart[k] = time - samples[segment].time;
    fraction[k] = samples[segment + 1].time - samples[segment].time;
  }
  for (std::size_t k = 0; k < last; ++k) {
    fraction[k] = fromStart[k] / fraction[k];
  }
  for (std::size_t k = 0; k < last; ++k) {
    const Sample& a = samples[segments[k]];
    const Sample& b = samples[segments[k] + 1];
    const AnglePair& from = a.anglesDeg[side];
    const AnglePair& to = b.anglesDeg[side];
    curve[k] = {from[0] + fraction[k] * (to[0] - from[0]),
                from[1] + fraction[k] * (to[1] - from[1])};
  }
  curve[last] = samples.back().anglesDeg[side]; // the closing foot strike
}

} // namespace

double RealismReport::footOffPercent(Side side) const {
  return strides(side) > 0 ? events.legs[static_cast<int>(side)].footOffPercent : kNotAvailable;
}

double RealismReport::doubleSupportPercent() const {
  return events.strides() > 0 ? events.doubleSupportPercent() : kNotAvailable;
}

RealismReference::RealismReference(std::shared_ptr<const NormativeReference> reference)
    : reference_(std::move(reference)) {
  if (!reference_) {
    throw std::invalid_argument("RealismAccumulator: no normative reference");
  }
  if (reference_->classes.empty()) {
    throw std::invalid_argument("normative reference " + reference_->source + " has no classes");
  }
  scoreGridByClass_.reserve(reference_->classes.size());
  cycleCurvesByClass_.reserve(reference_->classes.size());
  for (const NormativeClass& cls : reference_->classes) {
    const auto thighMean = cls.thighAngleMeanDeg();
    const NormativeCurve& knee = cls.curve(NormativeQuantity::KneeFlexion);
    ScoreGrid& grid = scoreGridByClass_.emplace_back();
    for (std::size_t k = 0; k < kScoreCycleSamples; ++k) {
      grid[k] = {thighMean[k], knee.meanDeg[k]};
    }
    cycleCurvesByClass_.push_back({toPercentSamples(thighMean),
                                   toPercentSamples(cls.thighAngleSdStandInDeg()),
                                   toPercentSamples(knee.meanDeg), toPercentSamples(knee.sdDeg)});
  }
}

RealismAccumulator::RealismAccumulator(NormativeReference reference)
    : RealismAccumulator(std::make_shared<const NormativeReference>(std::move(reference))) {}

RealismAccumulator::RealismAccumulator(std::shared_ptr<const NormativeReference> reference)
    : RealismAccumulator(std::make_shared<const RealismReference>(std::move(reference))) {}

RealismAccumulator::RealismAccumulator(std::shared_ptr<const RealismReference> reference)
    : reference_(std::move(reference)) {
  if (!reference_) {
    throw std::invalid_argument("RealismAccumulator: no prepared normative reference");
  }
  frames_.reserve(kReservedFrameSamples);
  for (auto& leg : legs_) {
    leg.gvsSumsByClass.assign(reference_->normative().classes.size(), {0.0, 0.0});
  }
}

void RealismAccumulator::addEventFrame(const FrameData& frame, std::span<const GaitEvent> events) {
  const bool strikes = std::any_of(events.begin(), events.end(), [](const GaitEvent& event) {
    return event.type == GaitEventType::FootStrike;
  });
  if (strikes || legs_[0].recording || legs_[1].recording) {
    frames_.push_back(sampleOf(frame)); // a stride starting here needs it too
  }
  for (const Stride& stride : detector_.completedStrides()) {
    finishStride(stride.side);
  }
  for (const GaitEvent& event : events) {
    if (event.type == GaitEventType::FootStrike) {
      LegRecord& leg = legs_[static_cast<int>(event.side)];
      leg.start = frames_.size() - 1;
      leg.recording = true;
    }
  }
  if (!frame.walking()) {
    // Outside the gait cycle the detector ends the strides in progress (and starts none).
    for (auto& leg : legs_) {
      leg.recording = false;
    }
  }
  // The frames before every stride in progress are no longer needed: dropped once they fill
  // half the buffer (so that dropping moves few frames, rarely; a default walk never does).
  std::size_t keep = frames_.size();
  for (const LegRecord& leg : legs_) {
    if (leg.recording) {
      keep = std::min(keep, leg.start);
    }
  }
  if (keep == frames_.size()) {
    frames_.clear(); // no stride in progress
  } else if (2 * keep >= frames_.capacity()) {
    frames_.erase(frames_.begin(), frames_.begin() + static_cast<std::ptrdiff_t>(keep));
    for (LegRecord& leg : legs_) {
      leg.start = leg.recording ? leg.start - keep : 0;
    }
  }
}

void RealismAccumulator::finishStride(Side side) {
  LegRecord& leg = legs_[static_cast<int>(side)];
  if (!leg.recording || frames_.size() < leg.start + 2) {
    throw std::logic_error("RealismAccumulator: a stride completed that was not recorded");
  }
  StrideCurve curve; // every sample written by resampleStride
  resampleStride(std::span<const FrameSample>(frames_).subspan(leg.start),
                 static_cast<std::size_t>(side), curve);
  // The score grid (0, 2, …, 100 %) is every second output sample: resampleCycle's time of
  // sample k of 51, duration·k/50, is bit for bit its time of sample 2k of 101,
  // duration·2k/100 (doubling is exact and both quotients are correctly rounded).
  for (std::size_t c = 0; c < reference_->scoreGridByClass_.size(); ++c) {
    const AnglePair sums = sumsOfSquares(curve, reference_->scoreGridByClass_[c]);
    leg.gvsSumsByClass[c][0] += std::sqrt(sums[0] / kScoreCycleSamples);
    leg.gvsSumsByClass[c][1] += std::sqrt(sums[1] / kScoreCycleSamples);
  }
  for (std::size_t k = 0; k < kOutputCycleSamples; ++k) {
    leg.thighSumDeg[k] += curve[k][0];
    leg.kneeSumDeg[k] += curve[k][1];
  }
}

RealismReport RealismAccumulator::report(double speedMetresPerSecond, double legLengthMetres,
                                         std::string_view referenceClass) const {
  RealismReport report;
  report.speedMetresPerSecond = speedMetresPerSecond;
  report.dimensionlessSpeed = dimensionlessSpeed(speedMetresPerSecond, legLengthMetres);
  const NormativeReference& reference = reference_->normative();
  const NormativeClass& cls =
      chooseReferenceClass(reference, report.dimensionlessSpeed, referenceClass);
  const auto c = static_cast<std::size_t>(&cls - reference.classes.data());
  report.referenceClass = cls.name;
  report.referenceClassByName = !referenceClass.empty();
  report.referenceDimensionlessSpeed = cls.dimensionlessSpeedMean;
  report.referenceFootOffPercent = cls.footOffPercent.value_or(kNotAvailable);
  report.events = detector_.summary();

  double sumOfSquares = 0.0;
  for (int s = 0; s < 2; ++s) {
    const LegRecord& leg = legs_[s];
    const int strides = report.events.legs[s].strides;
    if (strides > 0) {
      report.scores.gvsThighDeg[s] = leg.gvsSumsByClass[c][0] / strides;
      report.scores.gvsKneeDeg[s] = leg.gvsSumsByClass[c][1] / strides;
    }
    sumOfSquares += report.scores.gvsThighDeg[s] * report.scores.gvsThighDeg[s] +
                    report.scores.gvsKneeDeg[s] * report.scores.gvsKneeDeg[s];
    report.cycle.thighDeg[s] = meanOf(leg.thighSumDeg, strides);
    report.cycle.kneeDeg[s] = meanOf(leg.kneeSumDeg, strides);
  }
  report.scores.gpsDeg = std::sqrt(sumOfSquares / 4.0); // NaN when a GVS is
  report.gpsByClassDeg.reserve(reference.classes.size());
  for (std::size_t k = 0; k < reference.classes.size(); ++k) {
    double sum = 0.0;
    for (int s = 0; s < 2; ++s) {
      const int strides = report.events.legs[s].strides;
      for (const double gvsSum : legs_[s].gvsSumsByClass[k]) {
        const double gvs = strides > 0 ? gvsSum / strides : kNotAvailable;
        sum += gvs * gvs;
      }
    }
    report.gpsByClassDeg.push_back(std::sqrt(sum / 4.0));
  }
  const RealismReference::CycleCurves& curves = reference_->cycleCurvesByClass_[c];
  report.cycle.referenceThighMeanDeg = curves.thighMeanDeg;
  report.cycle.referenceThighSdDeg = curves.thighSdDeg;
  report.cycle.referenceKneeMeanDeg = curves.kneeMeanDeg;
  report.cycle.referenceKneeSdDeg = curves.kneeSdDeg;

  // Peak knee flexion in swing: the averaged right knee after the mean foot off.
  if (report.strides(Side::Right) > 0) {
    const auto& knee = report.cycle.kneeDeg[static_cast<int>(Side::Right)];
    const double footOff = report.footOffPercent(Side::Right);
    for (std::size_t k = 0; k < kOutputCycleSamples; ++k) {
      const bool inSwing = static_cast<double>(k) >= footOff;
      if (inSwing && !(knee[k] <= report.kneePeakSwingDeg)) { // the first of equal peaks
        report.kneePeakSwingDeg = knee[k];
        report.kneePeakSwingPercent = static_cast<double>(k);
      }
    }
  }
  return report;
}

RealismReport computeRealism(const NormativeReference& reference, std::span<const FrameData> frames,
                             double speedMetresPerSecond, double legLengthMetres,
                             std::string_view referenceClass) {
  RealismAccumulator accumulator(reference);
  for (const FrameData& frame : frames) {
    accumulator.add(frame);
  }
  return accumulator.report(speedMetresPerSecond, legLengthMetres, referenceClass);
}

} // namespace gaitscope::analysis
