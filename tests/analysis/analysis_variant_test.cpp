// The analysis reads the facts the solver publishes, never a phase number: a walking model
// that is not the seed (seven phases of unequal length with a hold on both feet,
// tests/solver/test_variant/) is checked, measured and cut into strides as its cycle says,
// each number derived here from the variant's own phase lengths.
#include <gtest/gtest.h>

#include "gaitscope/analysis/check.h"
#include "gaitscope/analysis/gait_events.h"
#include "gaitscope/analysis/metrics.h"
#include "gaitscope/solver/walk.h"
#include "seven_phase_variant.h"

using namespace gaitscope;
using namespace gaitscope::analysis;
using namespace gaitscope::params;
using namespace gaitscope::solver;
using test_support::sevenPhaseModel;
using test_support::SevenPhaseVariant;

namespace {

struct Lengths {
  int n, hold, cycle; ///< frames of a walking phase, of the hold, of a cycle
};
Lengths lengthsOf(const GaitParameters& p) {
  const int hold = SevenPhaseVariant::holdFrames(p);
  return {p.stepsPerState, hold, 6 * p.stepsPerState + hold};
}

} // namespace

TEST(SevenPhaseVariantCheck, PassesCheckWithItsOwnCyclesAndLandings) {
  const GaitParameters p;
  const GaitModel model = sevenPhaseModel(p);
  const CheckResult result = checkWalk(model);
  EXPECT_TRUE(result.completed());
  EXPECT_TRUE(result.passed());
  const GaitMetrics& m = result.metrics;
  const Lengths l = lengthsOf(p);
  EXPECT_EQ(m.frames, 1 + p.cycles * l.cycle);
  EXPECT_EQ(m.cycles, p.cycles);
  EXPECT_DOUBLE_EQ(m.cycleDuration, l.cycle * p.timeStep);
  EXPECT_DOUBLE_EQ(m.cadence, 2.0 * 60.0 / (l.cycle * p.timeStep));
  for (const LegMetrics& leg : m.legs) {
    EXPECT_EQ(leg.landings, p.cycles); // one step of each leg per cycle
    EXPECT_LE(leg.maxStanceSlip, kMaxStanceSlip);
  }
}

TEST(SevenPhaseVariantCheck, StridesAreTheSeedsDistanceOverTheLongerCycle) {
  // The hold moves nothing: each cycle covers the seed's distance in more time.
  const GaitParameters p;
  const GaitMetrics seed = checkWalk(GaitModel(p)).metrics;
  const GaitMetrics seven = checkWalk(sevenPhaseModel(p)).metrics;
  const Lengths l = lengthsOf(p);
  EXPECT_NEAR(seven.strideLength, seed.strideLength, 1e-12);
  EXPECT_NEAR(seven.speed, seed.speed * (6.0 * l.n) / l.cycle, 1e-12);
}

TEST(SevenPhaseVariantEvents, StridesHaveTheHoldAsDoubleSupport) {
  const GaitParameters p;
  const auto frames = simulateWalk(sevenPhaseModel(p));
  const GaitEventLog log = detectGaitEvents(frames);
  const Lengths l = lengthsOf(p);
  // Each leg is planted from its landing through the hold (or the other leg's cycle) until
  // the other leg has landed and pivoted: 3 N + hold frames of the cycle; both feet carry
  // the body only during the hold.
  const double footOff = 100.0 * (3 * l.n + l.hold) / l.cycle;
  const double doubleSupport = 100.0 * l.hold / l.cycle;
  ASSERT_EQ(log.strides.size(), 2u * (p.cycles - 1));
  for (const Stride& stride : log.strides) {
    EXPECT_EQ(stride.nextStrikeFrame - stride.strikeFrame, l.cycle);
    EXPECT_NEAR(stride.durationSeconds(), l.cycle * p.timeStep, 1e-9);
    EXPECT_NEAR(stride.footOffPercent, footOff, 1e-9);
    EXPECT_NEAR(stride.doubleSupportPercent, doubleSupport, 1e-9);
  }
  EXPECT_NEAR(log.summary.doubleSupportPercent(), doubleSupport, 1e-9);
  // The seed has none.
  EXPECT_NEAR(detectGaitEvents(simulateWalk(GaitModel(p))).summary.doubleSupportPercent(), 0.0,
              1e-12);
}

TEST(SevenPhaseVariantEvents, TheStreamingDetectorMatchesThePublishedFacts) {
  const GaitParameters p;
  GaitEventDetector detector;
  const auto frames = simulateWalk(sevenPhaseModel(p));
  for (std::size_t i = 0; i < frames.size(); ++i)
    for (const GaitEvent& event : detector.add(frames[i])) {
      const FrameData& at = frames[static_cast<std::size_t>(event.frame)];
      const LegFrame& leg = at.leg(event.side);
      EXPECT_TRUE(event.type == GaitEventType::FootOff ? leg.footOff : leg.footStrike)
          << toString(event.type) << " at frame " << event.frame;
    }
  // The right foot lands once a cycle; it lifts at frame 0 and once a cycle.
  EXPECT_EQ(detector.summary().footStrikes[0], p.cycles);
  EXPECT_EQ(detector.summary().footOffs[0], p.cycles + 1);
}
