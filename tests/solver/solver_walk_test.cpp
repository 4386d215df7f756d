// The seed's walk: the end conditions of each state, stance feet, mirror symmetry,
// periodicity, continuity, solved targets, the paper solver's landing shift, and reversal
// (the invariants every model keeps on every frame: solver_every_model_test.cpp).
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "gaitscope/analysis/metrics.h"
#include "gaitscope/solver/walk.h"
#include "walk_support.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;

using namespace gaitscope;
using gaitscope::test_support::framesOf;
using gaitscope::test_support::lastFrameOf;

namespace {

double distance(const glm::dvec3& a, const glm::dvec3& b) {
  return glm::length(a - b);
}

class DefaultWalk : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    parameters_ = new GaitParameters();
    parameters_->cycles = 4;
    model_ = new GaitModel(*parameters_);
    frames_ = new std::vector<FrameData>(simulateWalk(*model_));
  }
  static void TearDownTestSuite() {
    delete frames_;
    delete model_;
    delete parameters_;
  }
  static const GaitParameters& p() { return *parameters_; }
  static const std::vector<FrameData>& frames() { return *frames_; }
  static GaitParameters* parameters_;
  static GaitModel* model_;
  static std::vector<FrameData>* frames_;
};
GaitParameters* DefaultWalk::parameters_ = nullptr;
GaitModel* DefaultWalk::model_ = nullptr;
std::vector<FrameData>* DefaultWalk::frames_ = nullptr;

} // namespace

TEST_F(DefaultWalk, ProducesTheExpectedFrames) {
  ASSERT_EQ(static_cast<int>(frames().size()), expectedFrameCount(*model_));
  EXPECT_EQ(static_cast<int>(frames().size()), 1 + 4 * 6 * p().stepsPerState);
  for (std::size_t i = 0; i < frames().size(); ++i) {
    EXPECT_EQ(frames()[i].frame, static_cast<int>(i));
    EXPECT_NEAR(frames()[i].time, i * p().timeStep, 1e-12);
  }
  EXPECT_EQ(frames().front().state, 0);
  // States run 1..6 in order, N frames each.
  for (int cycle = 1; cycle <= 4; ++cycle) {
    for (int state = 1; state <= 6; ++state) {
      EXPECT_EQ(static_cast<int>(framesOf(frames(), cycle, state).size()), p().stepsPerState);
    }
  }
}

TEST_F(DefaultWalk, State1EndsWithTheShankVerticalAtThetaMax) {
  for (int cycle = 1; cycle <= 4; ++cycle) {
    const FrameData& end = lastFrameOf(frames(), cycle, 1);
    EXPECT_NEAR(end.leg(Side::Right).hipAngle, test_support::radians(p().thetaMaxDeg), 1e-9);
    EXPECT_NEAR(end.joint(Joint::KneeR).x, end.joint(Joint::FootR).x, 1e-9) << "shank vertical";
    const FrameData& mirror = lastFrameOf(frames(), cycle, 4);
    EXPECT_NEAR(mirror.leg(Side::Left).hipAngle, test_support::radians(p().thetaMaxDeg), 1e-9);
    EXPECT_NEAR(mirror.joint(Joint::KneeL).x, mirror.joint(Joint::FootL).x, 1e-9);
  }
}

TEST_F(DefaultWalk, State2EndsWithTheFootOnTheGroundAtTheStepTarget) {
  for (int cycle = 1; cycle <= 4; ++cycle) {
    const FrameData& end = lastFrameOf(frames(), cycle, 2);
    EXPECT_NEAR(end.joint(Joint::FootR).y, 0.0, 1e-9);
    EXPECT_NEAR(end.joint(Joint::FootR).x - end.joint(Joint::FootL).x, p().stepLength, 1e-9);
    const FrameData& mirror = lastFrameOf(frames(), cycle, 5);
    EXPECT_NEAR(mirror.joint(Joint::FootL).y, 0.0, 1e-9);
    EXPECT_NEAR(mirror.joint(Joint::FootL).x - mirror.joint(Joint::FootR).x, p().stepLength, 1e-9);
  }
}

TEST_F(DefaultWalk, State3EndsWithAStraightStanceLegUnderTheHip) {
  const double leg = p().upperLegLength + p().lowerLegLength;
  for (int cycle = 1; cycle <= 4; ++cycle) {
    const FrameData& end = lastFrameOf(frames(), cycle, 3);
    EXPECT_EQ(end.leg(Side::Right).kneeFlexion, 0.0);
    EXPECT_NEAR(end.joint(Joint::HipR).x, end.joint(Joint::FootR).x, 1e-9);
    EXPECT_NEAR(end.joint(Joint::HipR).y, leg, 1e-9);
    const FrameData& mirror = lastFrameOf(frames(), cycle, 6);
    EXPECT_EQ(mirror.leg(Side::Left).kneeFlexion, 0.0);
    EXPECT_NEAR(mirror.joint(Joint::HipL).x, mirror.joint(Joint::FootL).x, 1e-9);
  }
}

TEST_F(DefaultWalk, States4To6MirrorStates1To3) {
  // In steady state, the left leg in States 4–6 of cycle c does what the right leg does in
  // States 1–3 of cycle c + 1 (and vice versa), one step length further back.
  for (int cycle = 2; cycle <= 3; ++cycle) {
    for (int k = 0; k < 3; ++k) {
      const auto mirrored = framesOf(frames(), cycle, 4 + k);
      const auto original = framesOf(frames(), cycle + 1, 1 + k);
      ASSERT_EQ(mirrored.size(), original.size());
      for (std::size_t i = 0; i < original.size(); ++i) {
        for (int side = 0; side < 2; ++side) {
          EXPECT_NEAR(mirrored[i].legs[1 - side].hipAngle, original[i].legs[side].hipAngle, 1e-9);
          EXPECT_NEAR(mirrored[i].legs[1 - side].kneeFlexion, original[i].legs[side].kneeFlexion,
                      1e-9);
        }
        EXPECT_NEAR(original[i].joint(Joint::FootR).x - mirrored[i].joint(Joint::FootL).x,
                    p().stepLength, 1e-9);
        EXPECT_NEAR(original[i].joint(Joint::Pelvis).x - mirrored[i].joint(Joint::Pelvis).x,
                    p().stepLength, 1e-9);
        EXPECT_NEAR(original[i].joint(Joint::FootR).z, -mirrored[i].joint(Joint::FootL).z, 1e-12);
      }
    }
  }
}

TEST_F(DefaultWalk, IsPeriodicFromTheSecondCycle) {
  const int perCycle = model_->framesPerCycle();
  const double stride = 2.0 * p().stepLength;
  for (std::size_t i = 1 + perCycle; i + perCycle < frames().size(); ++i) {
    const FrameData& a = frames()[i];
    const FrameData& b = frames()[i + perCycle];
    EXPECT_EQ(a.state, b.state);
    EXPECT_DOUBLE_EQ(a.cyclePercent, b.cyclePercent);
    for (std::size_t j = 0; j < kJointCount; ++j) {
      EXPECT_NEAR(b.joints[j].x - a.joints[j].x, stride, 1e-9);
      EXPECT_NEAR(b.joints[j].y, a.joints[j].y, 1e-9);
      EXPECT_NEAR(b.joints[j].z, a.joints[j].z, 1e-12);
    }
  }
}

TEST_F(DefaultWalk, MovesContinuouslyIncludingThroughTheSingularBand) {
  // Bounds from the parameters: a joint moves at most a few centimetres per 10 ms frame,
  // a knee at most the larger of the lift rate and the swing rate (plus slack).
  const double maxKneeStep =
      1.5 * std::max(test_support::radians(p().thetaMaxDeg) / p().stepsPerState,
                     test_support::radians(p().swingDzetaDeg));
  bool sawBand = false;
  for (std::size_t i = 1; i < frames().size(); ++i) {
    for (std::size_t j = 0; j < kJointCount; ++j) {
      EXPECT_LT(distance(frames()[i].joints[j], frames()[i - 1].joints[j]), 0.06)
          << kJointNames[j] << " at frame " << i;
    }
    for (int side = 0; side < 2; ++side) {
      const auto& now = frames()[i].legs[side];
      const auto& before = frames()[i - 1].legs[side];
      sawBand = sawBand || now.singular;
      EXPECT_LT(std::abs(now.kneeFlexion - before.kneeFlexion), maxKneeStep) << "frame " << i;
      EXPECT_LT(std::abs(now.hipAngle - before.hipAngle), maxKneeStep) << "frame " << i;
    }
  }
  EXPECT_TRUE(sawBand) << "a straight-legged stance must pass through the singular band";
}

TEST_F(DefaultWalk, SolvedLegsHitTheirTargetsAndNameTheirBranch) {
  bool sawSingularBranch = false;
  bool sawRegularBranch = false;
  for (const auto& f : frames()) {
    for (const auto& leg : f.legs) {
      EXPECT_LT(leg.ikResidual, 1e-9);
      sawSingularBranch = sawSingularBranch || leg.branch == IkBranch::Singular;
      sawRegularBranch = sawRegularBranch || leg.branch == IkBranch::Regular;
    }
  }
  EXPECT_TRUE(sawSingularBranch);
  EXPECT_TRUE(sawRegularBranch);
}

TEST(WalkSolvers, PaperSolverShowsTheLandingShiftTheCorrectedOneDoesNot) {
  GaitParameters parameters;
  parameters.cycles = 2;
  const GaitModel corrected(parameters);
  parameters.solver = SolverMode::Paper;
  const GaitModel paper(parameters);
  const auto correctedFrames = simulateWalk(corrected);
  const auto paperFrames = simulateWalk(paper);
  const GaitMetrics good = computeMetrics(corrected, correctedFrames);
  const GaitMetrics shifted = computeMetrics(paper, paperFrames);
  for (int side = 0; side < 2; ++side) {
    EXPECT_LE(good.legs[side].maxLandingError, 1e-6);
    EXPECT_LE(good.legs[side].maxLandingFloat, 1e-6);
    EXPECT_LE(good.legs[side].maxStanceSlip, 1e-6);
    EXPECT_GT(shifted.legs[side].maxLandingError + shifted.legs[side].maxLandingFloat, 1e-3);
  }
  EXPECT_TRUE(good.meetsLimits());
  EXPECT_FALSE(shifted.meetsLimits());
}

TEST(WalkReversal, StopsTurnsInTheWorldAndWalksBack) {
  GaitParameters parameters;
  parameters.cycles = 3;
  parameters.reverseAtCycle = 1;
  const GaitModel model(parameters);
  const auto frames = simulateWalk(model);
  ASSERT_EQ(static_cast<int>(frames.size()), expectedFrameCount(model));
  const double leg = parameters.upperLegLength + parameters.lowerLegLength;
  // Continuity through the stop and the turn.
  for (std::size_t i = 1; i < frames.size(); ++i) {
    for (std::size_t j = 0; j < kJointCount; ++j) {
      EXPECT_LT(distance(frames[i].joints[j], frames[i - 1].joints[j]), 0.06)
          << kJointNames[j] << " at frame " << i;
    }
  }
  // The turn: State 0 frames after cycle 1 with the feet on the ground and the pelvis fixed.
  std::vector<FrameData> turn;
  for (const auto& f : frames) {
    if (f.state == 0 && f.frame > 0) {
      turn.push_back(f);
    }
  }
  ASSERT_EQ(static_cast<int>(turn.size()), parameters.stepsPerState + parameters.turnFrames);
  const FrameData& standing = turn[parameters.stepsPerState - 1];
  EXPECT_NEAR(standing.joint(Joint::FootL).y, 0.0, 1e-9);
  EXPECT_NEAR(standing.joint(Joint::FootR).y, 0.0, 1e-9);
  for (std::size_t i = parameters.stepsPerState; i < turn.size(); ++i) {
    EXPECT_NEAR(turn[i].joint(Joint::FootR).y, 0.0, 1e-9);
    EXPECT_NEAR(turn[i].joint(Joint::FootL).y, 0.0, 1e-9);
    EXPECT_NEAR(turn[i].joint(Joint::Pelvis).y, leg, 1e-9);
    EXPECT_NEAR(turn[i].joint(Joint::Pelvis).x, standing.joint(Joint::Pelvis).x, 1e-9);
    EXPECT_NEAR(turn[i].joint(Joint::Pelvis).z, standing.joint(Joint::Pelvis).z, 1e-9);
  }
  EXPECT_NEAR(turn.back().heading, std::numbers::pi, 1e-12);
  EXPECT_EQ(turn.back().direction, -1);
  // Facing −x, the right foot is on the −z side.
  EXPECT_LT(turn.back().joint(Joint::FootR).z, 0.0);
  // Afterwards it walks toward −x for the remaining two cycles.
  const FrameData& last = frames.back();
  EXPECT_EQ(last.direction, -1);
  EXPECT_NEAR(last.joint(Joint::Pelvis).x - standing.joint(Joint::Pelvis).x,
              -2 * 2 * parameters.stepLength, 1e-9);
  EXPECT_TRUE(computeMetrics(model, frames).meetsLimits());
}

TEST(WalkDirectionTest, LeftWalksTowardMinusX) {
  GaitParameters parameters;
  parameters.cycles = 1;
  parameters.direction = WalkDirection::Left;
  const auto frames = simulateWalk(GaitModel(parameters));
  EXPECT_EQ(frames.back().direction, -1);
  EXPECT_NEAR(frames.back().joint(Joint::Pelvis).x, -2 * parameters.stepLength, 1e-9);
}

TEST(WalkSimulatorTest, InteractiveReverseTakesEffectAtTheNextDoubleStance) {
  GaitParameters parameters;
  parameters.cycles = 2;
  WalkSimulator simulator{GaitModel(parameters)};
  simulator.setEndless(true);
  while (simulator.current().state != 2) {
    simulator.advance();
  }
  simulator.requestReverse();
  // Walks on to the end of State 3, then stops and turns.
  while (simulator.current().state != 0) {
    EXPECT_LE(simulator.current().state, 3);
    simulator.advance();
  }
  int guard = 0;
  while (simulator.current().state == 0 && guard++ < 1000) {
    simulator.advance();
  }
  EXPECT_EQ(simulator.current().state, 1);
  EXPECT_EQ(simulator.current().direction, -1);
  EXPECT_FALSE(simulator.finished());
}

TEST(WalkSimulatorTest, AdvancingAFinishedWalkIsALogicError) {
  GaitParameters parameters;
  parameters.cycles = 1;
  WalkSimulator simulator{GaitModel(parameters)};
  while (!simulator.finished()) {
    simulator.advance();
  }
  EXPECT_THROW(simulator.advance(), std::logic_error);
}
