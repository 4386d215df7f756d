// check with realism (checkWalk with a normative reference): the same report as the realism
// analysis of the stored walk, the per-class GPS, the GPS limit in the verdict, and an
// unknown class rejected before any frame is run.
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gaitscope/check.h"
#include "gaitscope/metrics.h"
#include "gaitscope/walk.h"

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
