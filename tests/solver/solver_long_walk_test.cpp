// A walk of about 10^6 frames of each model, streamed frame by frame as `check` runs it (nothing
// kept): the bones keep their lengths on every frame, stance feet do not creep, the gait stays
// periodic to the rounding of the world coordinates, the metrics equal a short walk's, and
// memory stays flat.
#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include <gtest/gtest.h>

#include "gaitscope/analysis/check.h"
#include "gaitscope/analysis/metrics.h"
#include "gaitscope/solver/walk.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;

using namespace gaitscope;

namespace {

constexpr int kTargetFrames = 1'000'000;

/// Peak resident memory of this process, bytes.
double peakResidentBytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) * 1024.0; // Linux reports KiB
}

/// The pose at the first frame of State 1 of a cycle.
struct CycleStart {
  int cycle = 0;
  std::array<glm::dvec3, kJointCount> joints{};
  std::array<LegFrame, 2> legs{};
};

/// A walk of about 10^6 frames of `parameters`' model: every invariant below.
void expectAMillionFramesKeepEveryInvariantInFlatMemory(GaitParameters parameters) {
  const int framesPerCycle = 6 * parameters.stepsPerState;
  parameters.cycles = (kTargetFrames + framesPerCycle - 1) / framesPerCycle; // 9260
  const GaitModel model(parameters);
  ASSERT_GE(expectedFrameCount(model), kTargetFrames);
  const double u = parameters.upperLegLength, L = parameters.lowerLegLength;

  MetricsAccumulator metrics(model);
  double worstThigh = 0.0, worstShank = 0.0;
  // Stance creep: how far a stance foot gets from where its stance began.
  std::array<std::optional<glm::dvec3>, 2> stanceStart;
  double worstCreep = 0.0;
  std::optional<CycleStart> second, last;
  int previousState = -1;
  long long frames = 0;
  simulateWalk(model, [&](const FrameData& frame) {
    ++frames;
    metrics.add(frame);
    const std::array<std::array<Joint, 3>, 2> chains = {
        {{Joint::HipR, Joint::KneeR, Joint::FootR}, {Joint::HipL, Joint::KneeL, Joint::FootL}}};
    for (int side = 0; side < 2; ++side) {
      const glm::dvec3& hip = frame.joint(chains[side][0]);
      const glm::dvec3& knee = frame.joint(chains[side][1]);
      const glm::dvec3& foot = frame.joint(chains[side][2]);
      worstThigh = std::max(worstThigh, std::abs(glm::length(knee - hip) - u));
      worstShank = std::max(worstShank, std::abs(glm::length(foot - knee) - L));
      if (!frame.legs[side].stance) {
        stanceStart[side].reset();
      } else if (!stanceStart[side]) {
        stanceStart[side] = foot;
      } else {
        worstCreep = std::max(worstCreep, glm::length(foot - *stanceStart[side]));
      }
    }
    if (frame.state == 1 && previousState != 1) {
      const CycleStart start{frame.cycle, frame.joints, frame.legs};
      if (frame.cycle == 2)
        second = start;
      last = start;
    }
    previousState = frame.state;
  });
  ASSERT_EQ(frames, expectedFrameCount(model));

  // Bone lengths on every frame.
  EXPECT_LT(worstThigh, 1e-9);
  EXPECT_LT(worstShank, 1e-9);

  // Stance feet stay put to the rounding of coordinates ~10 km from the origin.
  EXPECT_LT(worstCreep, 1e-9);
  const GaitMetrics result = metrics.result();
  EXPECT_TRUE(result.meetsLimits());
  for (const LegMetrics& leg : result.legs)
    EXPECT_LT(leg.maxStanceSlip, 1e-9);

  // Periodicity: from the second cycle on (the first starts from rest, docs/model.md) each
  // cycle starts in the same pose, one stride further. Joint angles are computed relative
  // to the body, so they repeat exactly; world positions carry the rounding of two
  // additions of a step per cycle at |x| up to the end of the walk.
  ASSERT_TRUE(second && last);
  ASSERT_EQ(last->cycle, parameters.cycles);
  const double stride = 2.0 * parameters.stepLength;
  const double shift = (last->cycle - second->cycle) * stride;
  const double farthest = std::abs(last->joints[index(Joint::Pelvis)].x) + 1.0;
  const double roundingBound =
      2.0 * parameters.cycles * std::numeric_limits<double>::epsilon() * farthest;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    SCOPED_TRACE(kJointNames[j]);
    EXPECT_NEAR(last->joints[j].x - second->joints[j].x, shift, roundingBound);
    EXPECT_NEAR(last->joints[j].y, second->joints[j].y, 1e-12);
    EXPECT_NEAR(last->joints[j].z, second->joints[j].z, 1e-12);
  }
  for (int side = 0; side < 2; ++side) {
    EXPECT_NEAR(last->legs[side].hipAngle, second->legs[side].hipAngle, 1e-9);
    EXPECT_NEAR(last->legs[side].kneeFlexion, second->legs[side].kneeFlexion, 1e-9);
  }

  // No drift in the metrics. Maxima equal a three-cycle walk's; per-cycle band counts are
  // linear in the cycles: the first cycle (from rest) plus cycles − 1 periodic ones, the
  // periodic one being the difference between a three- and a two-cycle walk.
  const auto shortWalk = [&](int cycles) {
    GaitParameters shortParameters = parameters;
    shortParameters.cycles = cycles;
    return checkWalk(GaitModel(shortParameters)).metrics;
  };
  const GaitMetrics two = shortWalk(2), three = shortWalk(3);
  const double cycles = parameters.cycles;
  const auto extrapolated = [&](double LegMetrics::*perCycle, int side) {
    const double first2 = two.legs[side].*perCycle * 2.0;
    const double periodic = three.legs[side].*perCycle * 3.0 - first2;
    return (first2 + (cycles - 2.0) * periodic) / cycles;
  };
  EXPECT_EQ(result.cycles, parameters.cycles);
  EXPECT_NEAR(result.strideLength, three.strideLength, 1e-9 * three.strideLength);
  EXPECT_NEAR(result.speed, three.speed, 1e-9 * three.speed);
  EXPECT_NEAR(result.maxIkResidual, 0.0, 1e-9);
  for (int side = 0; side < 2; ++side) {
    SCOPED_TRACE(side == 0 ? "right" : "left");
    const LegMetrics& leg = result.legs[side];
    EXPECT_EQ(leg.landings, parameters.cycles);
    EXPECT_NEAR(leg.maxLandingError, 0.0, 1e-9);
    EXPECT_NEAR(leg.maxLandingFloat, 0.0, 1e-9);
    EXPECT_NEAR(leg.maxPenetration, 0.0, 1e-9);
    EXPECT_NEAR(leg.maxKneeStepOutBandDeg, three.legs[side].maxKneeStepOutBandDeg, 1e-9);
    EXPECT_NEAR(leg.maxKneeStepInBandDeg, three.legs[side].maxKneeStepInBandDeg, 1e-9);
    const double entries = extrapolated(&LegMetrics::singularEntriesPerCycle, side);
    const double time = extrapolated(&LegMetrics::singularTimePerCycle, side);
    EXPECT_GT(time, 0.0);
    EXPECT_NEAR(leg.singularEntriesPerCycle, entries, 1e-9 * entries);
    EXPECT_NEAR(leg.singularTimePerCycle, time, 1e-9 * time);
  }

  // Flat memory: the frames alone would take sizeof(FrameData) x 10^6, about 490 MB.
  EXPECT_LT(peakResidentBytes(), 100e6);
}

} // namespace

TEST(LongWalk, AMillionFramesKeepEveryInvariantInFlatMemory) {
  expectAMillionFramesKeepEveryInvariantInFlatMemory(GaitParameters{});
}

TEST(LongWalk, AMillionFramesOfTheExtendedModelKeepEveryInvariantInFlatMemory) {
  GaitParameters parameters;
  parameters.model = "extended";
  expectAMillionFramesKeepEveryInvariantInFlatMemory(parameters);
}
