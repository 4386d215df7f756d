// The extended model's walk: the seed's guarantees beyond those every model keeps
// (solver_every_model_test.cpp: bones, knees, the ground, planted feet, copies): no slip, solved
// targets and both IK branches, no pop; its own structure (phases, contact facts, periodicity from
// the first cycle, mirrored legs, a pelvis that never stops, a stance knee out of the
// singular band), the stop, the turn and the walk back, interactive reverses, and any
// number of cycles.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "extended_plan.h"
#include "gaitscope/analysis/gait_events.h"
#include "gaitscope/analysis/metrics.h"
#include "gaitscope/solver/walk.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;

namespace {

double distance(const glm::dvec3& a, const glm::dvec3& b) {
  return glm::length(a - b);
}

GaitParameters extendedParameters(int cycles = 4) {
  GaitParameters p;
  p.model = "extended";
  p.cycles = cycles;
  return p;
}

class ExtendedWalkTest : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    model_ = new GaitModel(extendedParameters());
    frames_ = new std::vector<FrameData>(simulateWalk(*model_));
  }
  static void TearDownTestSuite() {
    delete frames_;
    delete model_;
  }
  static const GaitParameters& p() { return model_->parameters(); }
  static const std::vector<FrameData>& frames() { return *frames_; }
  static extended::Timing timing() { return extended::timingOf(p()); }
  static GaitModel* model_;
  static std::vector<FrameData>* frames_;
};
GaitModel* ExtendedWalkTest::model_ = nullptr;
std::vector<FrameData>* ExtendedWalkTest::frames_ = nullptr;

} // namespace

TEST_F(ExtendedWalkTest, ProducesTheStartThenFourPhasesPerCycle) {
  const extended::Timing t = timing();
  ASSERT_EQ(static_cast<int>(frames().size()), expectedFrameCount(*model_));
  EXPECT_EQ(static_cast<int>(frames().size()), 1 + t.singleSupport + 4 * t.cycle);
  EXPECT_EQ(t.cycle, model_->framesPerCycle());
  EXPECT_EQ(model_->cycle().count(), 4);
  EXPECT_EQ(model_->cycle().startFrames(), t.singleSupport);
  for (std::size_t i = 0; i < frames().size(); ++i) {
    EXPECT_EQ(frames()[i].frame, static_cast<int>(i));
    EXPECT_NEAR(frames()[i].time, i * p().timeStep, 1e-12);
  }
  // Frame 0 and the start from rest are outside the cycle; then D, S, D, S frames of phases
  // 1, 2, 3, 4 in every cycle, its last frame the cycle's end at 100 %.
  for (int i = 0; i <= t.singleSupport; ++i)
    EXPECT_EQ(frames()[i].state, 0);
  const int lengths[] = {t.doubleSupport, t.singleSupport, t.doubleSupport, t.singleSupport};
  std::size_t i = 1 + t.singleSupport;
  for (int cycle = 1; cycle <= 4; ++cycle) {
    for (int phase = 1; phase <= 4; ++phase) {
      for (int k = 1; k <= lengths[phase - 1]; ++k, ++i) {
        ASSERT_LT(i, frames().size());
        EXPECT_EQ(frames()[i].state, phase);
        EXPECT_EQ(frames()[i].cycle, cycle);
      }
    }
    EXPECT_TRUE(frames()[i - 1].cycleEnd);
    EXPECT_DOUBLE_EQ(frames()[i - 1].cyclePercent, 100.0);
  }
  EXPECT_EQ(i, frames().size());
  int cycleEnds = 0;
  for (const FrameData& f : frames())
    cycleEnds += f.cycleEnd;
  EXPECT_EQ(cycleEnds, 4);
}

TEST_F(ExtendedWalkTest, NoFootGoesBelowTheGroundAndPlantedFeetDoNotSlip) {
  for (const auto& f : frames()) {
    EXPECT_GE(f.joint(Joint::FootR).y, -1e-12) << "frame " << f.frame;
    EXPECT_GE(f.joint(Joint::FootL).y, -1e-12) << "frame " << f.frame;
  }
  // (Planted feet stay put for every model: solver_every_model_test.cpp.)
  const GaitMetrics metrics = computeMetrics(*model_, frames());
  EXPECT_TRUE(metrics.meetsLimits());
  for (const LegMetrics& leg : metrics.legs) {
    EXPECT_LE(leg.maxStanceSlip, 1e-9);
    EXPECT_LE(leg.maxLandingError, 1e-9); // each step lands step_length ahead
    EXPECT_EQ(leg.landings, 4);
  }
  EXPECT_EQ(metrics.cycles, 4);
}

TEST_F(ExtendedWalkTest, SolvedLegsHitTheirTargetsAndUseBothBranches) {
  bool sawSingular = false, sawRegular = false;
  for (const auto& f : frames()) {
    for (const auto& leg : f.legs) {
      EXPECT_LE(leg.ikResidual, 1e-9);
      sawSingular = sawSingular || leg.branch == IkBranch::Singular;
      sawRegular = sawRegular || leg.branch == IkBranch::Regular;
    }
  }
  EXPECT_TRUE(sawSingular) << "the start from a straight standing leg is singular";
  EXPECT_TRUE(sawRegular);
  EXPECT_LE(computeMetrics(*model_, frames()).maxIkResidual, 1e-9);
}

TEST_F(ExtendedWalkTest, ContactFactsAreTheStanceChangesAndTheDetectedEvents) {
  const GaitEventLog log = detectGaitEvents(frames());
  std::vector<std::array<int, 3>> fromFlags; // (type, side, frame)
  for (std::size_t i = 0; i < frames().size(); ++i) {
    for (int s = 0; s < 2; ++s) {
      const LegFrame& leg = frames()[i].legs[s];
      const bool before = i > 0 && frames()[i - 1].legs[s].stance;
      const bool after = i + 1 < frames().size() && frames()[i + 1].legs[s].stance;
      EXPECT_EQ(leg.footStrike, leg.stance && i > 0 && !before) << "frame " << i;
      EXPECT_EQ(leg.footOff, leg.stance && i + 1 < frames().size() && !after) << "frame " << i;
      if (leg.footStrike)
        fromFlags.push_back({0, s, static_cast<int>(i)});
      if (leg.footOff)
        fromFlags.push_back({1, s, static_cast<int>(i)});
    }
  }
  std::vector<std::array<int, 3>> detected;
  for (const GaitEvent& event : log.events)
    detected.push_back({event.type == GaitEventType::FootStrike ? 0 : 1,
                        static_cast<int>(event.side), event.frame});
  std::sort(fromFlags.begin(), fromFlags.end(),
            [](const auto& a, const auto& b) { return a[2] < b[2] || (a[2] == b[2] && a < b); });
  std::sort(detected.begin(), detected.end(),
            [](const auto& a, const auto& b) { return a[2] < b[2] || (a[2] == b[2] && a < b); });
  EXPECT_EQ(fromFlags, detected);
  // A foot strike of the cycle lands s ahead of the other foot.
  for (const FrameData& f : frames()) {
    for (int s = 0; s < 2; ++s) {
      if (!f.legs[s].footStrike || f.state == 0)
        continue;
      const Joint own = s == 0 ? Joint::FootR : Joint::FootL;
      const Joint other = s == 0 ? Joint::FootL : Joint::FootR;
      EXPECT_NEAR(f.joint(own).x - f.joint(other).x, p().stepLength, 1e-12);
    }
  }
}

TEST_F(ExtendedWalkTest, IsPeriodicFromTheFirstCycleAndTheLegsMirrorHalfACycleApart) {
  const extended::Timing t = timing();
  const std::size_t first = 1 + t.singleSupport; // the first frame of cycle 1
  const double stride = 2.0 * p().stepLength;
  for (std::size_t k = 0; k < static_cast<std::size_t>(t.cycle); ++k) {
    for (int c = 1; c < 4; ++c) {
      const FrameData& a = frames()[first + k];
      const FrameData& b = frames()[first + k + c * t.cycle];
      for (int s = 0; s < 2; ++s) {
        EXPECT_NEAR(a.legs[s].hipAngle, b.legs[s].hipAngle, 1e-9);
        EXPECT_NEAR(a.legs[s].kneeFlexion, b.legs[s].kneeFlexion, 1e-9);
      }
      EXPECT_NEAR(b.joint(Joint::Pelvis).x - a.joint(Joint::Pelvis).x, c * stride, 1e-9);
      EXPECT_NEAR(b.joint(Joint::Pelvis).y, a.joint(Joint::Pelvis).y, 1e-12);
    }
    // Half a cycle later the left leg does what the right one did.
    const FrameData& now = frames()[first + k];
    const FrameData& half = frames()[first + k + t.half];
    EXPECT_NEAR(now.leg(Side::Right).hipAngle, half.leg(Side::Left).hipAngle, 1e-9);
    EXPECT_NEAR(now.leg(Side::Right).kneeFlexion, half.leg(Side::Left).kneeFlexion, 1e-9);
    EXPECT_EQ(now.leg(Side::Right).stance, half.leg(Side::Left).stance);
  }
}

TEST_F(ExtendedWalkTest, MovesContinuouslyWithoutAPop) {
  // No joint moves faster than validation allows (8° per percent of the cycle), and no
  // joint point jumps: the hip moves at most twice its mean speed per frame, a foot at most
  // its swing's distance over a few frames.
  const double maxAngleStep =
      extended::kMaxJointRateDegPerPercent * 100.0 / timing().cycle * std::numbers::pi / 180.0;
  for (std::size_t i = 1; i < frames().size(); ++i) {
    for (std::size_t j = 0; j < kJointCount; ++j)
      EXPECT_LT(distance(frames()[i].joints[j], frames()[i - 1].joints[j]), 0.06)
          << kJointNames[j] << " at frame " << i;
    for (int s = 0; s < 2; ++s) {
      const LegFrame& now = frames()[i].legs[s];
      const LegFrame& before = frames()[i - 1].legs[s];
      EXPECT_LE(std::abs(now.kneeFlexion - before.kneeFlexion), maxAngleStep + 1e-9)
          << "frame " << i;
      EXPECT_LE(std::abs(now.hipAngle - before.hipAngle), maxAngleStep + 1e-9) << "frame " << i;
    }
  }
}

TEST_F(ExtendedWalkTest, ThePelvisNeverStopsAndTheStanceKneeLeavesTheSingularBand) {
  const extended::Timing t = timing();
  const std::size_t first = 1 + t.singleSupport;
  const double mean = 2.0 * p().stepLength / t.cycle;
  bool stanceOutOfBand = false, stanceInBand = false;
  for (std::size_t i = first + 1; i < frames().size(); ++i) {
    const double step = frames()[i].joint(Joint::Pelvis).x - frames()[i - 1].joint(Joint::Pelvis).x;
    EXPECT_GE(step, extended::kMinPelvisSpeedFraction * mean) << "frame " << i;
    for (const LegFrame& leg : frames()[i].legs) {
      if (!leg.stance)
        continue;
      (leg.singular ? stanceInBand : stanceOutOfBand) = true;
    }
  }
  EXPECT_TRUE(stanceOutOfBand) << "a flexed stance knee is regular: det J is not zero there";
  EXPECT_TRUE(stanceInBand) << "mid-stance, nearly straight, is in the band";
}

TEST(ExtendedWalkReversal, StopsTurnsInTheWorldAndWalksBack) {
  GaitParameters parameters = extendedParameters(3);
  parameters.reverseAtCycle = 1;
  const GaitModel model(parameters);
  const auto frames = simulateWalk(model);
  ASSERT_EQ(static_cast<int>(frames.size()), expectedFrameCount(model));
  const extended::Timing t = extended::timingOf(parameters);
  const double leg = parameters.upperLegLength + parameters.lowerLegLength;
  for (std::size_t i = 1; i < frames.size(); ++i)
    for (std::size_t j = 0; j < kJointCount; ++j)
      EXPECT_LT(distance(frames[i].joints[j], frames[i - 1].joints[j]), 0.06)
          << kJointNames[j] << " at frame " << i;
  // After cycle 1: the stop (S frames), the turn, the start again, all outside the cycle.
  const std::size_t stopStart = 1 + t.singleSupport + t.cycle;
  const std::size_t turnStart = stopStart + t.singleSupport;
  const FrameData& standing = frames[turnStart - 1];
  EXPECT_EQ(standing.state, 0);
  EXPECT_NEAR(standing.joint(Joint::FootR).y, 0.0, 1e-12);
  EXPECT_NEAR(standing.joint(Joint::FootL).y, 0.0, 1e-12);
  EXPECT_NEAR(standing.joint(Joint::Pelvis).y, leg, 1e-9);
  EXPECT_NEAR(standing.joint(Joint::FootR).x, standing.joint(Joint::FootL).x, 1e-12);
  for (std::size_t i = turnStart; i < turnStart + parameters.turnFrames; ++i) {
    EXPECT_EQ(frames[i].state, 0);
    EXPECT_FALSE(frames[i].legs[0].stance || frames[i].legs[1].stance);
    EXPECT_NEAR(frames[i].joint(Joint::Pelvis).x, standing.joint(Joint::Pelvis).x, 1e-9);
    EXPECT_NEAR(frames[i].joint(Joint::FootR).y, 0.0, 1e-12);
  }
  const FrameData& turned = frames[turnStart + parameters.turnFrames - 1];
  EXPECT_NEAR(turned.heading, std::numbers::pi, 1e-12);
  EXPECT_EQ(turned.direction, -1);
  EXPECT_LT(turned.joint(Joint::FootR).z, 0.0); // facing −x, the right foot is on the −z side
  // Two more cycles toward −x: the start (s − x0), two strides, back to that pelvis offset.
  const FrameData& last = frames.back();
  EXPECT_EQ(last.direction, -1);
  EXPECT_TRUE(last.cycleEnd);
  EXPECT_NEAR(last.joint(Joint::FootR).x - standing.joint(Joint::FootR).x,
              -(parameters.stepLength + 2 * 2 * parameters.stepLength), 1e-9);
  const GaitMetrics metrics = computeMetrics(model, frames);
  EXPECT_TRUE(metrics.meetsLimits());
  EXPECT_EQ(metrics.cycles, 3);
}

TEST(ExtendedWalkReversal, InteractiveReverseTakesEffectAtTheNextFootStrike) {
  WalkSimulator simulator{GaitModel(extendedParameters(2))};
  simulator.setEndless(true);
  while (simulator.current().state != 2)
    simulator.advance();
  simulator.requestReverse();
  // Walks on to the left foot's strike (the end of phase 2), then stops and turns.
  int strikes = 0;
  bool liftAnnounced = false;
  while (simulator.current().state != 0) {
    EXPECT_EQ(simulator.current().state, 2);
    liftAnnounced = simulator.current().legs[0].footOff;
    simulator.advance();
  }
  EXPECT_TRUE(liftAnnounced) << "the strike's frame says the trailing foot lifts next";
  const FrameData& stopFirst = simulator.current();
  EXPECT_FALSE(stopFirst.legs[0].stance) << "the trailing (right) foot lifts to stop";
  int guard = 0;
  while (simulator.current().state == 0 && guard++ < 1000) {
    strikes += simulator.current().legs[0].footStrike;
    simulator.advance();
  }
  EXPECT_EQ(simulator.current().state, 1);
  EXPECT_EQ(simulator.current().direction, -1);
  EXPECT_GE(strikes, 1);
}

TEST(ExtendedWalkSimulator, WalksLeftAndFinishesAfterItsCycles) {
  GaitParameters parameters = extendedParameters(1);
  parameters.direction = WalkDirection::Left;
  WalkSimulator simulator{GaitModel(parameters)};
  while (!simulator.finished())
    simulator.advance();
  EXPECT_EQ(simulator.current().direction, -1);
  EXPECT_TRUE(simulator.current().cycleEnd);
  // The start puts the right foot s ahead, one cycle two steps more.
  EXPECT_NEAR(simulator.current().joint(Joint::FootR).x, -3 * parameters.stepLength, 1e-9);
  EXPECT_THROW(simulator.advance(), std::logic_error);
}
