// check with realism (checkWalk with a normative reference): the same report as the realism
// analysis of the stored walk, the per-class GPS, the GPS limit in the verdict, and an
// unknown class rejected before any frame is run; a prepared reference scores the same, and
// long strides average like the stored walk.
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gaitscope/analysis/check.h"
#include "gaitscope/analysis/gait_cycle.h"
#include "gaitscope/analysis/gait_events.h"
#include "gaitscope/analysis/metrics.h"
#include "gaitscope/io/data_paths.h"
#include "gaitscope/solver/walk.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::io;

using namespace gaitscope;

namespace {

const NormativeReference& shippedReference() {
  static const NormativeReference reference =
      loadNormativeReference(std::filesystem::path(GAITSCOPE_SOURCE_DIR) / "data" / "normative" /
                             std::string(kNormativeDataFileName));
  return reference;
}

CheckResult checkDefault(std::string referenceClass = {}, std::optional<double> maxGps = {}) {
  CheckOptions options;
  options.reference = &shippedReference();
  options.referenceClass = std::move(referenceClass);
  options.maxGpsDeg = maxGps;
  return checkWalk(GaitModel(GaitParameters{}), options);
}

} // namespace

TEST(CheckRealism, SameReportAsTheRealismOfTheStoredWalk) {
  const GaitModel model{GaitParameters{}};
  const std::vector<FrameData> frames = simulateWalk(model);
  const RealismReport stored = computeRealism(
      shippedReference(), frames, computeMetrics(model, frames).speed, model.legLength());
  const CheckResult result = checkDefault();
  ASSERT_TRUE(result.realism);
  const RealismReport& streamed = *result.realism;
  EXPECT_EQ(streamed.referenceClass, "free");
  EXPECT_FALSE(streamed.referenceClassByName);
  EXPECT_EQ(streamed.dimensionlessSpeed, stored.dimensionlessSpeed);
  EXPECT_EQ(streamed.scores.gpsDeg, stored.scores.gpsDeg);
  for (int s = 0; s < 2; ++s) {
    EXPECT_EQ(streamed.scores.gvsThighDeg[s], stored.scores.gvsThighDeg[s]);
    EXPECT_EQ(streamed.scores.gvsKneeDeg[s], stored.scores.gvsKneeDeg[s]);
  }
  EXPECT_NEAR(streamed.scores.gpsDeg, 10.11, 0.005); // docs/model.md
}

TEST(CheckRealism, GpsByClassIsTheGpsAgainstEachClassByName) {
  const CheckResult bySpeed = checkDefault();
  const auto& classes = shippedReference().classes;
  ASSERT_EQ(bySpeed.realism->gpsByClassDeg.size(), classes.size());
  for (std::size_t c = 0; c < classes.size(); ++c) {
    const CheckResult named = checkDefault(classes[c].name);
    EXPECT_TRUE(named.realism->referenceClassByName);
    EXPECT_EQ(named.realism->referenceClass, classes[c].name);
    EXPECT_DOUBLE_EQ(bySpeed.realism->gpsByClassDeg[c], named.realism->scores.gpsDeg)
        << classes[c].name;
  }
}

TEST(CheckRealism, AGpsLimitJudgesTheWalkOnlyWhenSet) {
  const CheckResult reported = checkDefault();
  EXPECT_TRUE(reported.passed()) << "realism is reported, not judged, without a limit";
  const double gps = reported.realism->scores.gpsDeg;
  EXPECT_TRUE(checkDefault({}, gps).passed()) << "a GPS at the limit passes";
  EXPECT_FALSE(checkDefault({}, std::nextafter(gps, 0.0)).passed());
  EXPECT_FALSE(checkDefault({}, 7.0).passed());
  EXPECT_TRUE(checkDefault({}, 7.0).metrics.meetsLimits()) << "only the GPS fails";
}

TEST(CheckRealism, AGpsLimitFailsAWalkWithoutACompleteStride) {
  GaitParameters parameters;
  parameters.cycles = 1;
  CheckOptions options;
  options.reference = &shippedReference();
  EXPECT_TRUE(checkWalk(GaitModel(parameters), options).passed());
  options.maxGpsDeg = 1000.0;
  const CheckResult result = checkWalk(GaitModel(parameters), options);
  EXPECT_TRUE(std::isnan(result.realism->scores.gpsDeg));
  EXPECT_FALSE(result.passed()) << "a GPS that cannot be computed does not meet a limit";
}

TEST(CheckRealism, UnknownClassOrALimitWithoutReferenceIsRejected) {
  CheckOptions options;
  options.reference = &shippedReference();
  options.referenceClass = "brisk";
  EXPECT_THROW(checkWalk(GaitModel(GaitParameters{}), options), UnknownReferenceClassError);
  CheckOptions noReference;
  noReference.maxGpsDeg = 7.0;
  EXPECT_THROW(checkWalk(GaitModel(GaitParameters{}), noReference), std::invalid_argument);
}

// A reference prepared once (as the atlas lends it to every cell) scores exactly as the
// reference prepared per walk, for every class; one prepared from other data is refused.
TEST(CheckRealism, PreparedReferenceGivesTheSameReportBitForBit) {
  const RealismReference prepared(std::shared_ptr<const NormativeReference>(
      std::shared_ptr<const void>(), &shippedReference()));
  EXPECT_EQ(&prepared.normative(), &shippedReference());
  GaitParameters parameters;
  parameters.cycles = 4;
  const GaitModel model(parameters);
  for (const std::string referenceClass : {"", "slow", "fast"}) {
    CheckOptions perWalk;
    perWalk.reference = &shippedReference();
    perWalk.referenceClass = referenceClass;
    CheckOptions lent = perWalk;
    lent.preparedReference = &prepared;
    CheckOptions preparedOnly = lent;
    preparedOnly.reference = nullptr;
    const RealismReport expected = *checkWalk(model, perWalk).realism;
    for (const CheckOptions* options : {&lent, &preparedOnly}) {
      const RealismReport report = *checkWalk(model, *options).realism;
      EXPECT_EQ(report.referenceClass, expected.referenceClass);
      EXPECT_EQ(report.gpsByClassDeg, expected.gpsByClassDeg);
      EXPECT_EQ(report.scores.gvsThighDeg, expected.scores.gvsThighDeg);
      EXPECT_EQ(report.scores.gvsKneeDeg, expected.scores.gvsKneeDeg);
      EXPECT_EQ(report.cycle.thighDeg, expected.cycle.thighDeg);
      EXPECT_EQ(report.cycle.kneeDeg, expected.cycle.kneeDeg);
      EXPECT_EQ(report.cycle.referenceThighMeanDeg, expected.cycle.referenceThighMeanDeg);
      EXPECT_EQ(report.cycle.referenceThighSdDeg, expected.cycle.referenceThighSdDeg);
      EXPECT_EQ(report.cycle.referenceKneeMeanDeg, expected.cycle.referenceKneeMeanDeg);
      EXPECT_EQ(report.cycle.referenceKneeSdDeg, expected.cycle.referenceKneeSdDeg);
    }
  }
  const NormativeReference copy = shippedReference();
  CheckOptions mismatched;
  mismatched.reference = &copy;
  mismatched.preparedReference = &prepared;
  EXPECT_THROW(checkWalk(model, mismatched), std::invalid_argument);
}

// Strides far longer than the frames the accumulator reserves (900 frames each), so that its
// buffer grows and drops finished frames: the averaged cycle is still, bit for bit, the mean
// of resampleCycle over each stride of the stored walk.
TEST(CheckRealism, LongStridesAverageTheResampledStridesOfTheStoredWalk) {
  GaitParameters parameters;
  parameters.stepsPerState = 150;
  parameters.timeStep *= 18.0 / 150.0; // the default lean over the same time
  parameters.cycles = 4;
  const GaitModel model(parameters);
  const std::vector<FrameData> frames = simulateWalk(model);
  CheckOptions options;
  options.reference = &shippedReference();
  const RealismReport report = *checkWalk(model, options).realism;

  GaitEventDetector detector;
  std::vector<Stride> strides;
  for (const FrameData& frame : frames) {
    detector.add(frame);
    for (const Stride& stride : detector.completedStrides())
      strides.push_back(stride);
  }
  for (const Side side : {Side::Right, Side::Left}) {
    const int s = static_cast<int>(side);
    std::array<double, kOutputCycleSamples> thighSum{}, kneeSum{};
    int count = 0;
    for (const Stride& stride : strides) {
      if (stride.side != side)
        continue;
      std::vector<double> times, thigh, knee;
      for (int f = stride.strikeFrame; f <= stride.nextStrikeFrame; ++f) {
        ASSERT_EQ(frames[f].frame, f);
        times.push_back(frames[f].time);
        thigh.push_back(frames[f].legs[s].hipAngle * 180.0 / std::numbers::pi);
        knee.push_back(frames[f].legs[s].kneeFlexion * 180.0 / std::numbers::pi);
      }
      ASSERT_GT(times.size(), 384u);
      std::array<double, kOutputCycleSamples> thighCurve{}, kneeCurve{};
      resampleCycle(times, thigh, thighCurve);
      resampleCycle(times, knee, kneeCurve);
      for (std::size_t k = 0; k < kOutputCycleSamples; ++k) {
        thighSum[k] += thighCurve[k];
        kneeSum[k] += kneeCurve[k];
      }
      ++count;
    }
    ASSERT_EQ(count, 3);
    ASSERT_EQ(report.strides(side), count);
    for (std::size_t k = 0; k < kOutputCycleSamples; ++k) {
      EXPECT_EQ(report.cycle.thighDeg[s][k], thighSum[k] / count) << s << " " << k;
      EXPECT_EQ(report.cycle.kneeDeg[s][k], kneeSum[k] / count) << s << " " << k;
    }
  }
}
