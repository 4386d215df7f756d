// ViewerState and WalkTimeline without a window: keys, playback, band jumps, reversal by
// re-simulation, live parameters, and the inspector's numbers (derived here independently
// from the frames and from det J = u·L·sin ζ).
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gaitscope/solver/kinematics.h"
#include "gaitscope/solver/walk.h"
#include "gaitscope_viewer/viewer_state.h"
#include "viewer_test_support.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;

namespace gaitscope::testing {
namespace {

using views::DisplayMode;
using views::KeyResult;
using views::ViewerParameter;
using views::ViewerState;

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

GaitModel defaultModel() {
  return GaitModel(GaitParameters{});
}

std::string fixed(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

/// Band entries by a direct scan, for comparison with the state's jumps.
std::vector<int> bandEntryFrames(std::span<const FrameData> frames, double threshold) {
  std::vector<int> entries;
  for (std::size_t i = 1; i < frames.size(); ++i)
    for (int s = 0; s < 2; ++s)
      if (frames[i].legs[s].absSinKnee < threshold &&
          frames[i - 1].legs[s].absSinKnee >= threshold) {
        entries.push_back(static_cast<int>(i));
        break;
      }
  return entries;
}

TEST(ViewerState, StartsOnTheConfiguredWalkPlayingAtFrameZero) {
  const GaitModel model = defaultModel();
  const ViewerState state(model);
  const auto expected = simulateWalk(model);
  ASSERT_EQ(state.frameCount(), static_cast<int>(expected.size()));
  for (std::size_t i = 0; i < expected.size(); ++i)
    ASSERT_TRUE(sameFrame(state.frames()[i], expected[i])) << "frame " << i;
  EXPECT_EQ(state.frame(), 0);
  EXPECT_TRUE(state.playing());
  EXPECT_EQ(state.displayMode(), DisplayMode::Full);
  EXPECT_DOUBLE_EQ(state.singularThreshold(), model.singularThreshold());
  EXPECT_EQ(state.direction(), +1);
}

TEST(ViewerState, F1AndF2ToggleTheFigureAndReturnToFull) {
  ViewerState state(defaultModel());
  EXPECT_EQ(state.handleKey("F1"), KeyResult::Handled);
  EXPECT_EQ(state.displayMode(), DisplayMode::Stick);
  state.handleKey("F1");
  EXPECT_EQ(state.displayMode(), DisplayMode::Full);
  state.handleKey("F2");
  EXPECT_EQ(state.displayMode(), DisplayMode::Legs);
  state.handleKey("F1"); // from legs, F1 goes to the stick figure
  EXPECT_EQ(state.displayMode(), DisplayMode::Stick);
  state.handleKey("F2");
  state.handleKey("F2");
  EXPECT_EQ(state.displayMode(), DisplayMode::Full);
}

TEST(ViewerState, PlaybackFollowsDtAndSpeed) {
  const GaitModel model = defaultModel();
  const double dt = model.parameters().timeStep; // 0.01 s per frame
  ViewerState state(model);
  EXPECT_TRUE(state.tick(10 * dt));
  EXPECT_EQ(state.frame(), 10);
  state.handleKey("greater"); // 2x
  state.tick(10 * dt);
  EXPECT_EQ(state.frame(), 30);
  state.handleKey("less");
  state.handleKey("less"); // 0.5x
  EXPECT_DOUBLE_EQ(state.speed(), 0.5);
  state.tick(10 * dt);
  EXPECT_EQ(state.frame(), 35);
  // Short ticks accumulate: 3 × 0.4 dt at 0.5x is 0.6 of a frame, 5 of them make 1.
  for (int i = 0; i < 5; ++i)
    state.tick(0.4 * dt);
  EXPECT_EQ(state.frame(), 36);
  state.handleKey("space");
  EXPECT_FALSE(state.playing());
  EXPECT_FALSE(state.tick(1.0));
  EXPECT_EQ(state.frame(), 36);
}

TEST(ViewerState, PlaybackStopsAtTheEndAndSpaceReplays) {
  ViewerState state(defaultModel());
  state.tick(1000.0);
  EXPECT_EQ(state.frame(), state.frameCount() - 1);
  EXPECT_FALSE(state.playing());
  state.handleKey("space");
  EXPECT_TRUE(state.playing());
  EXPECT_EQ(state.frame(), 0);
}

TEST(ViewerState, PeriodAndCommaStepOneFrameAndPause) {
  ViewerState state(defaultModel());
  state.handleKey("period");
  EXPECT_FALSE(state.playing());
  EXPECT_EQ(state.frame(), 1);
  state.handleKey("period");
  state.handleKey("comma");
  EXPECT_EQ(state.frame(), 1);
  state.handleKey("comma");
  state.handleKey("comma"); // clamped at 0
  EXPECT_EQ(state.frame(), 0);
  state.handleKey("End");
  EXPECT_EQ(state.frame(), state.frameCount() - 1);
  state.handleKey("period");
  EXPECT_EQ(state.frame(), state.frameCount() - 1);
}

TEST(ViewerState, ThresholdKeysStepByAHundredthWithinLimits) {
  ViewerState state(defaultModel()); // 0.10
  state.handleKey("plus");
  EXPECT_NEAR(state.singularThreshold(), 0.11, 1e-12);
  state.handleKey("equal");
  state.handleKey("KP_Add");
  EXPECT_NEAR(state.singularThreshold(), 0.13, 1e-12);
  state.handleKey("minus");
  state.handleKey("KP_Subtract");
  state.handleKey("minus");
  EXPECT_NEAR(state.singularThreshold(), 0.10, 1e-12);
  for (int i = 0; i < 30; ++i)
    state.handleKey("minus");
  EXPECT_NEAR(state.singularThreshold(), ViewerState::kThresholdStep, 1e-12);
  for (int i = 0; i < 80; ++i)
    state.handleKey("plus");
  EXPECT_NEAR(state.singularThreshold(), ViewerState::kMaxThreshold, 1e-12);
}

TEST(ViewerState, BracketsJumpBetweenEntriesIntoTheBand) {
  ViewerState state(defaultModel());
  state.setPlaying(false);
  const auto entries = bandEntryFrames(state.frames(), state.singularThreshold());
  ASSERT_GE(entries.size(), 3u) << "the default walk straightens each knee every cycle";
  for (int expected : entries) {
    ASSERT_TRUE(state.jumpToNextBandEntry());
    EXPECT_EQ(state.frame(), expected);
    // The entering knee is selected, and it is singular now but was not one frame earlier.
    ASSERT_EQ(state.selection().kind, views::ViewerSelection::Kind::Joint);
    const int side = state.selection().joint == Joint::KneeR ? 0 : 1;
    EXPECT_LT(state.frames()[expected].legs[side].absSinKnee, state.singularThreshold());
    EXPECT_GE(state.frames()[expected - 1].legs[side].absSinKnee, state.singularThreshold());
  }
  EXPECT_EQ(state.handleKey("bracketright"), KeyResult::Handled);
  EXPECT_EQ(state.frame(), entries.back()); // no further entry: stays, with a message
  EXPECT_NE(state.message().find("no entry"), std::string::npos);
  state.handleKey("bracketleft");
  EXPECT_EQ(state.frame(), entries[entries.size() - 2]);

  // A wider band is entered at other frames: the jumps follow the live threshold.
  for (int i = 0; i < 10; ++i)
    state.raiseThreshold();
  state.setFrame(0);
  state.jumpToNextBandEntry();
  EXPECT_EQ(state.frame(), bandEntryFrames(state.frames(), 0.2).front());
}

TEST(ViewerState, ChartPercentMapsToTheFrameOfThatCycle) {
  ViewerState state(defaultModel());
  // Cycle 1 is frames 1..6N (N = 18 per state); frame k of it is at k / (6N) · 100 %.
  const int perCycle = state.model().framesPerCycle();
  ASSERT_TRUE(state.setFrameAtCyclePercent(1, 50.0));
  EXPECT_EQ(state.frame(), perCycle / 2);
  ASSERT_TRUE(state.setFrameAtCyclePercent(2, 25.0));
  EXPECT_EQ(state.frame(), perCycle + perCycle / 4 + (perCycle % 4 ? 1 : 0));
  EXPECT_FALSE(state.setFrameAtCyclePercent(99, 10.0));
}

/// First frame after `from` where a stop (State 0) follows walking.
int firstStopAfter(std::span<const FrameData> frames, int from) {
  for (std::size_t i = static_cast<std::size_t>(from) + 1; i < frames.size(); ++i)
    if (frames[i].state == 0 && frames[i - 1].state != 0)
      return static_cast<int>(i);
  return -1;
}

TEST(ViewerState, OppositeArrowStopsTurnsAndWalksBackKeepingThePast) {
  const GaitModel model = defaultModel();
  ViewerState state(model);
  const auto original = std::vector<FrameData>(state.frames().begin(), state.frames().end());
  const int n = model.parameters().stepsPerState;
  const int k = 2 * n + 5; // State 3 of cycle 1, walking +x
  state.setPlaying(false);
  state.setFrame(k);
  ASSERT_EQ(state.currentFrame().state, 3);
  const auto revision = state.walkRevision();

  state.handleKey("Right"); // already walking +x: nothing changes
  EXPECT_EQ(state.walkRevision(), revision);

  state.handleKey("Left");
  EXPECT_GT(state.walkRevision(), revision);
  EXPECT_TRUE(state.reversalPending());
  EXPECT_EQ(state.direction(), +1); // still walking right until the double stance
  EXPECT_EQ(state.frame(), k);
  const auto frames = state.frames();
  for (int i = 0; i <= k; ++i)
    ASSERT_TRUE(sameFrame(frames[i], original[i])) << "the past changed at frame " << i;
  // The stop starts right after State 3 ends (frame 3N), as the core promises.
  const int stop = firstStopAfter(frames, k);
  EXPECT_EQ(stop, 3 * n + 1);
  for (int i = k; i < stop; ++i)
    ASSERT_TRUE(sameFrame(frames[i], original[i])) << "frame " << i;
  // Then the heading swings from 0 to π, and the walk resumes toward −x.
  int resume = stop;
  while (frames[resume].state == 0)
    ++resume;
  EXPECT_NEAR(frames[stop].heading, 0.0, 1e-12);
  EXPECT_NEAR(frames[resume].heading, std::numbers::pi, 1e-9);
  for (int i = resume; i < resume + 2 * n; ++i)
    EXPECT_EQ(frames[i].direction, -1);
  EXPECT_LT(frames[resume + 6 * n].joint(Joint::Pelvis).x, frames[resume].joint(Joint::Pelvis).x);
  state.setFrame(resume);
  EXPECT_EQ(state.direction(), -1);
  EXPECT_FALSE(state.reversalPending());
  // The timeline ends at the end of a cycle, at least a configured walk after the request.
  EXPECT_GE(state.frameCount() - 1 - k, model.parameters().cycles * model.framesPerCycle());
  EXPECT_EQ(frames.back().state, 6);
  EXPECT_NEAR(frames.back().cyclePercent, 100.0, 1e-9);
}

TEST(ViewerState, SameArrowBeforeTheStopCancelsTheReversal) {
  const GaitModel model = defaultModel();
  ViewerState state(model);
  const auto original = simulateWalk(model);
  state.setPlaying(false);
  state.setFrame(40);
  state.handleKey("Left");
  ASSERT_TRUE(state.reversalPending());
  state.setFrame(45); // still before the stop
  state.handleKey("Right");
  EXPECT_FALSE(state.reversalPending());
  EXPECT_EQ(state.direction(), +1);
  // The walk is the configured one again (walked on past its end, to the end of a cycle).
  ASSERT_GE(state.frameCount(), static_cast<int>(original.size()));
  EXPECT_LT(state.frameCount(), 45 + 2 * model.parameters().cycles * model.framesPerCycle());
  for (std::size_t i = 0; i < original.size(); ++i)
    ASSERT_TRUE(sameFrame(state.frames()[i], original[i])) << "frame " << i;
}

TEST(ViewerState, ArrowAtTheEndWalksOnAndDuringATurnAsksForTheNextOne) {
  const GaitModel model = defaultModel();
  ViewerState state(model);
  const int perCycle = model.framesPerCycle(), cycles = model.parameters().cycles;
  state.handleKey("End");
  state.handleKey("Right");
  EXPECT_EQ(state.frameCount(), 1 + 2 * cycles * perCycle);
  EXPECT_TRUE(state.playing());
  EXPECT_EQ(state.frames().back().cycle, 2 * cycles);

  // Reverse, go into the turn, and ask for +x again: the request waits for the turn to end
  // (the core would drop it during the turn) and turns the figure at the next double stance.
  state.setPlaying(false);
  state.setFrame(10);
  state.handleKey("Left");
  const int stop = firstStopAfter(state.frames(), 10);
  state.setFrame(stop + 20); // in the stop/turn
  ASSERT_EQ(state.currentFrame().state, 0);
  EXPECT_EQ(state.direction(), -1);
  state.handleKey("Right");
  EXPECT_TRUE(state.reversalPending());
  const int secondStop = firstStopAfter(state.frames(), stop + 20);
  ASSERT_GT(secondStop, 0);
  int resume = secondStop;
  while (state.frames()[resume].state == 0)
    ++resume;
  EXPECT_EQ(state.frames()[resume].direction, +1);
}

TEST(ViewerState, ValidParameterRecomputesInvalidOneShowsTheReason) {
  const GaitModel model = defaultModel();
  ViewerState state(model);
  state.setPlaying(false);
  state.setFrame(100);

  GaitParameters bad = model.parameters();
  bad.stepLength = 1.2; // longer than the legs reach
  const auto issues = validateParameters(bad);
  ASSERT_FALSE(issues.empty());
  const auto revision = state.walkRevision();
  EXPECT_FALSE(state.setParameter(ViewerParameter::StepLength, 1.2));
  EXPECT_EQ(state.walkRevision(), revision);
  EXPECT_TRUE(state.messageIsError());
  EXPECT_NE(state.message().find(issues.front().message()), std::string::npos) << state.message();
  EXPECT_DOUBLE_EQ(state.parameter(ViewerParameter::StepLength), 0.65);
  EXPECT_EQ(state.frame(), 100);

  GaitParameters good = model.parameters();
  good.stepLength = 0.6;
  good.lean.c2DegPerS2 = -500.0;
  ASSERT_TRUE(validateParameters(good).empty());
  ASSERT_TRUE(state.setParameter(ViewerParameter::StepLength, 0.6));
  ASSERT_TRUE(state.setParameter(ViewerParameter::LeanC2, -500.0));
  EXPECT_FALSE(state.messageIsError());
  EXPECT_EQ(state.walkRevision(), revision + 2);
  const auto expected = simulateWalk(GaitModel(good));
  ASSERT_EQ(state.frameCount(), static_cast<int>(expected.size()));
  for (std::size_t i = 0; i < expected.size(); ++i)
    ASSERT_TRUE(sameFrame(state.frames()[i], expected[i])) << "frame " << i;
  EXPECT_EQ(state.frame(), 100);
}

TEST(ViewerState, InspectorReportsTheSelectedLegAndFieldPoints) {
  const GaitModel model = defaultModel();
  ViewerState state(model);
  state.setPlaying(false);
  state.setFrame(60);
  const LegFrame& right = state.currentFrame().leg(Side::Right);
  state.selectJoint(Joint::KneeR);
  std::string text = state.inspectorText();
  EXPECT_NE(text.find("knee_r (right leg)"), std::string::npos) << text;
  EXPECT_NE(text.find(fixed("\xce\xb8 = %.1f", right.hipAngle * kDegPerRad)), std::string::npos);
  EXPECT_NE(text.find(fixed("\xce\xb6 = %.1f", right.kneeFlexion * kDegPerRad)), std::string::npos);
  EXPECT_NE(text.find(fixed("det J = %.4f", right.detJ)), std::string::npos);
  EXPECT_NE(text.find(fixed("|sin \xce\xb6| = %.4f", right.absSinKnee)), std::string::npos);
  EXPECT_NE(text.find(toString(right.branch)), std::string::npos);
  // The foot velocity ellipse's semi-axes and their ratio, the condition number.
  EXPECT_NE(text.find(fixed("\xcf\x83min = %.4f", right.sigmaMin)), std::string::npos) << text;
  EXPECT_NE(text.find(fixed("\xcf\x83max = %.3f", right.sigmaMax)), std::string::npos) << text;
  EXPECT_NE(
      text.find(fixed("\xcf\x83max/\xcf\x83min = cond J = %.1f", right.sigmaMax / right.sigmaMin)),
      std::string::npos)
      << text;

  // det J field point: u·L·sin ζ, here with ζ = 3° inside the 0.1 band (sin 3° ≈ 0.052).
  const double u = model.upperLeg(), lower = model.lowerLeg();
  state.selectDetJPoint(10.0, 3.0);
  text = state.inspectorText();
  EXPECT_NE(text.find(fixed("det J = u\xc2\xb7L\xc2\xb7sin \xce\xb6 = %.4f",
                            u * lower * std::sin(3.0 / kDegPerRad))),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("inside the singular band"), std::string::npos);
  state.selectDetJPoint(10.0, 30.0);
  EXPECT_NE(state.inspectorText().find("outside the band"), std::string::npos);

  // Workspace point: put the foot where forward kinematics puts it for ζ = 60°; the
  // inspector must recover |det J| = u·L·sin 60° from the position alone.
  const glm::dvec2 foot = footRelativeToHip({u, lower}, {10.0 / kDegPerRad, 60.0 / kDegPerRad});
  state.selectWorkspacePoint(foot.x, foot.y);
  text = state.inspectorText();
  EXPECT_NE(text.find(fixed("|det J| = %.4f", u * lower * std::sin(60.0 / kDegPerRad))),
            std::string::npos)
      << text;
  state.selectWorkspacePoint(0.0, -(u + lower) - 0.05);
  EXPECT_NE(state.inspectorText().find("out of reach"), std::string::npos);
}

TEST(ViewerState, WindowKeysAreReportedAndUnknownKeysIgnored) {
  ViewerState state(defaultModel());
  EXPECT_EQ(state.handleKey("s"), KeyResult::Screenshot);
  EXPECT_EQ(state.handleKey("r"), KeyResult::ResetCamera);
  EXPECT_EQ(state.handleKey("x"), KeyResult::Ignored);
  EXPECT_EQ(state.handleKey("w"), KeyResult::Ignored); // VTK's wireframe key is not bound
  EXPECT_FALSE(state.helpVisible());
  state.handleKey("h");
  EXPECT_TRUE(state.helpVisible());
  EXPECT_FALSE(state.quitRequested());
  EXPECT_EQ(state.handleKey("Escape"), KeyResult::Quit);
  EXPECT_TRUE(state.quitRequested());
  // Every key the help lists is one handleKey knows.
  const std::string help = views::viewerHelpText();
  for (const char* key :
       {"F1", "F2", "Left/Right", "space", "] / [", "+ / -", "> / <", "s ", "r ", "h ", "q / Esc"})
    EXPECT_NE(help.find(key), std::string::npos) << key;
}

} // namespace
} // namespace gaitscope::testing
