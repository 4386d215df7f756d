// Sagittal scores of a walk against normative data, one stride per leg in memory.
#include "gaitscope/realism.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace gaitscope {

static_assert(kScoreCycleSamples == kNormativeSamples,
              "scores are computed on the normative data's own grid");

namespace {

using ScoreCurve = std::array<double, kScoreCycleSamples>;

double degrees(double radians) {
  return radians * 180.0 / std::numbers::pi;
}

/// Samples reserved per leg for a stride, so that a walk's first strides do not grow the
/// buffer step by step (the default walk's stride has about 110 frames; longer ones grow it).
constexpr std::size_t kReservedStrideSamples = 256;

/// RMS over the score grid of (model − reference), the model given on the output grid
/// (0, 1, …, 100 %) of which the score grid is every second sample.
double rmsDifference(const CycleCurve& model101, const ScoreCurve& reference) {
  double sum = 0.0;
  for (std::size_t k = 0; k < kScoreCycleSamples; ++k) {
    const double difference = model101[2 * k] - reference[k];
    sum += difference * difference;
  }
  return std::sqrt(sum / kScoreCycleSamples);
}

CycleCurve meanOf(const CycleCurve& sum, int count) {
  CycleCurve mean{};
  for (std::size_t k = 0; k < kOutputCycleSamples; ++k) {
    mean[k] = count > 0 ? sum[k] / count : kNotAvailable;
  }
  return mean;
}

/// Both angles of one stride at 0, 1, …, 100 % in one pass: the same interpolation, in the
/// same expressions, as resampleCycle (so the same bits), without its checks (the detector
/// gives increasing times) and sharing each sample's time and fraction between the curves.
template <typename Sample>
void resampleStride(const std::vector<Sample>& samples, CycleCurve& thigh, CycleCurve& knee) {
  const double start = samples.front().time;
  const double duration = samples.back().time - start;
  constexpr std::size_t last = kOutputCycleSamples - 1;
  std::size_t segment = 0;
  for (std::size_t k = 0; k < last; ++k) {
    const double time = start + duration * static_cast<double>(k) / static_cast<double>(last);
    // The last segment whose start is at or before `time`. A stride of fewer frames than
    // output samples advances by at most one: that step without a branch to mispredict
    // (samples[segment + 1] exists, segment ≤ size − 2), any further steps in the loop.
    while (segment + 2 < samples.size() && samples[segment + 1].time <= time) {
      ++segment;
    }
    const Sample& a = samples[segment];
    const Sample& b = samples[segment + 1];
    const double fraction = (time - a.time) / (b.time - a.time);
    thigh[k] = a.thighDeg + fraction * (b.thighDeg - a.thighDeg);
    knee[k] = a.kneeDeg + fraction * (b.kneeDeg - a.kneeDeg);
  }
  thigh[last] = samples.back().thighDeg; // exactly the closing foot strike
  knee[last] = samples.back().kneeDeg;
}

} // namespace

double RealismReport::footOffPercent(Side side) const {
  return strides(side) > 0 ? events.legs[static_cast<int>(side)].footOffPercent : kNotAvailable;
}

double RealismReport::doubleSupportPercent() const {
  return events.strides() > 0 ? events.doubleSupportPercent() : kNotAvailable;
}

RealismAccumulator::RealismAccumulator(NormativeReference reference)
    : RealismAccumulator(std::make_shared<const NormativeReference>(std::move(reference))) {}

RealismAccumulator::RealismAccumulator(std::shared_ptr<const NormativeReference> reference)
    : reference_(std::move(reference)) {
  if (!reference_) {
    throw std::invalid_argument("RealismAccumulator: no normative reference");
  }
  if (reference_->classes.empty()) {
    throw std::invalid_argument("normative reference " + reference_->source + " has no classes");
  }
  for (auto& leg : legs_) {
    leg.samples.reserve(kReservedStrideSamples);
    leg.gvsSumsByClass.assign(reference_->classes.size(), {0.0, 0.0});
  }
}

void RealismAccumulator::add(const FrameData& frame) {
  const auto events = detector_.add(frame);
  // This frame belongs to every stride in progress (a stride ends with its closing strike).
  for (int s = 0; s < 2; ++s) {
    LegRecord& leg = legs_[s];
    if (leg.recording) {
      leg.samples.push_back(
          {frame.time, degrees(frame.legs[s].hipAngle), degrees(frame.legs[s].kneeFlexion)});
    }
  }
  for (const Stride& stride : detector_.completedStrides()) {
    finishStride(stride.side);
  }
  for (const GaitEvent& event : events) {
    if (event.type != GaitEventType::FootStrike) {
      continue;
    }
    LegRecord& leg = legs_[static_cast<int>(event.side)];
    leg.samples.assign(1, {frame.time, degrees(frame.leg(event.side).hipAngle),
                           degrees(frame.leg(event.side).kneeFlexion)});
    leg.recording = true;
  }
  if (frame.state == 0) {
    // Outside States 1–6 the detector ends the strides in progress (and starts none).
    for (auto& leg : legs_) {
      leg.recording = false;
      leg.samples.clear();
    }
  }
}

void RealismAccumulator::finishStride(Side side) {
  LegRecord& leg = legs_[static_cast<int>(side)];
  if (!leg.recording || leg.samples.size() < 2) {
    throw std::logic_error("RealismAccumulator: a stride completed that was not recorded");
  }
  CycleCurve thigh101, knee101; // every sample written below
  resampleStride(leg.samples, thigh101, knee101);
  // The score grid (0, 2, …, 100 %) is every second output sample: resampleCycle's time of
  // sample k of 51, duration·k/50, is bit for bit its time of sample 2k of 101,
  // duration·2k/100 (doubling is exact and both quotients are correctly rounded).
  const auto& classes = reference_->classes;
  for (std::size_t c = 0; c < classes.size(); ++c) {
    const auto& kneeMean = classes[c].curve(NormativeQuantity::KneeFlexion).meanDeg;
    leg.gvsSumsByClass[c][0] += rmsDifference(thigh101, classes[c].thighAngleMeanDeg());
    leg.gvsSumsByClass[c][1] += rmsDifference(knee101, kneeMean);
  }
  for (std::size_t k = 0; k < kOutputCycleSamples; ++k) {
    leg.thighSumDeg[k] += thigh101[k];
    leg.kneeSumDeg[k] += knee101[k];
  }
}

RealismReport RealismAccumulator::report(double speedMetresPerSecond, double legLengthMetres,
                                         std::string_view referenceClass) const {
  RealismReport report;
  report.speedMetresPerSecond = speedMetresPerSecond;
  report.dimensionlessSpeed = dimensionlessSpeed(speedMetresPerSecond, legLengthMetres);
  const NormativeReference& reference = *reference_;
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
  report.cycle.referenceThighMeanDeg = toPercentSamples(cls.thighAngleMeanDeg());
  report.cycle.referenceThighSdDeg = toPercentSamples(cls.thighAngleSdStandInDeg());
  report.cycle.referenceKneeMeanDeg =
      toPercentSamples(cls.curve(NormativeQuantity::KneeFlexion).meanDeg);
  report.cycle.referenceKneeSdDeg =
      toPercentSamples(cls.curve(NormativeQuantity::KneeFlexion).sdDeg);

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

} // namespace gaitscope
