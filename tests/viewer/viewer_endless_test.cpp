// The endless viewer walk (gaitscope view's default): it plays past the configured frames,
// keeps a bounded moving window, is the same walk as a long simulateWalk, and reversals
// still keep the past once the window has moved. The configured length stops as before.
#include <algorithm>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "gaitscope/solver/walk.h"
#include "gaitscope_viewer/viewer_state.h"
#include "viewer_test_support.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;

namespace gaitscope::testing {
namespace {

using views::ViewerState;
using views::WalkLength;
using views::WalkTimeline;

GaitModel modelWithCycles(int cycles) {
  GaitParameters parameters;
  parameters.cycles = cycles;
  return GaitModel(parameters);
}

int windowCapacity(const GaitModel& model) {
  return WalkTimeline::kWindowCycles * model.framesPerCycle() + 1;
}

TEST(EndlessViewer, PlaysPastTheConfiguredFramesWithABoundedWindow) {
  const GaitModel model = modelWithCycles(3);
  ViewerState state(model, WalkLength::Endless);
  ASSERT_TRUE(state.endless());
  EXPECT_EQ(state.frameCount(), expectedFrameCount(model)); // starts as the configured walk
  // 40 s of wall time at 1×: 4000 frames of 10 ms, far past the configured 325.
  const int ticks = 400;
  int largestWindow = 0;
  for (int i = 0; i < ticks; ++i) {
    state.tick(0.1);
    largestWindow = std::max(largestWindow, state.frameCount());
    ASSERT_TRUE(state.playing()) << "stopped at tick " << i;
  }
  EXPECT_EQ(state.currentFrame().frame, 10 * ticks);
  EXPECT_GT(state.currentFrame().frame, expectedFrameCount(model));
  EXPECT_LE(largestWindow, windowCapacity(model));
  EXPECT_GT(state.firstFrameNumber(), 0); // the oldest frames were dropped
  EXPECT_EQ(state.frames().front().frame, state.firstFrameNumber());
  // Consecutive frame numbers, and the same walk a long configured run produces.
  const auto reference = simulateWalk(modelWithCycles(45));
  ASSERT_GT(static_cast<int>(reference.size()), state.frames().back().frame);
  for (const FrameData& frame : state.frames())
    ASSERT_TRUE(sameFrame(frame, reference[static_cast<std::size_t>(frame.frame)]))
        << "frame " << frame.frame;
  EXPECT_NE(state.timeRangeText().find("last 10 cycles"), std::string::npos);
}

TEST(EndlessViewer, EndKeyAndStepForwardWalkOnPlayingNeverStops) {
  const GaitModel model = modelWithCycles(1);
  ViewerState state(model, WalkLength::Endless);
  state.handleKey("End");
  const int last = state.currentFrame().frame;
  EXPECT_FALSE(state.playing());
  state.handleKey("period"); // one more frame exists: it is made on demand
  EXPECT_EQ(state.currentFrame().frame, last + 1);
  state.handleKey("space");
  EXPECT_TRUE(state.playing());
  state.tick(2.0);
  EXPECT_EQ(state.currentFrame().frame, last + 1 + 200);
}

TEST(EndlessViewer, AReversalAfterTheWindowMovedKeepsThePastAndTurns) {
  const GaitModel model = modelWithCycles(3);
  ViewerState state(model, WalkLength::Endless);
  for (int i = 0; i < 200; ++i) // 20 s: the window has moved on
    state.tick(0.1);
  ASSERT_GT(state.firstFrameNumber(), 0);
  state.setPlaying(false);
  const auto before = std::vector<FrameData>(state.frames().begin(), state.frames().end());
  const int at = state.frame();
  const auto revision = state.walkRevision();
  state.handleKey("Left");
  EXPECT_GT(state.walkRevision(), revision);
  EXPECT_TRUE(state.reversalPending());
  for (int i = 0; i <= at; ++i)
    ASSERT_TRUE(
        sameFrame(state.frames()[static_cast<std::size_t>(i)], before[static_cast<std::size_t>(i)]))
        << "the past changed at index " << i;
  // Play on through the stop and the turn: the figure walks toward −x, for as long as we
  // play, with consecutive frame numbers and a bounded window.
  state.setPlaying(true);
  for (int i = 0; i < 100; ++i)
    state.tick(0.1);
  EXPECT_EQ(state.currentFrame().direction, -1);
  EXPECT_NEAR(state.currentFrame().heading, std::numbers::pi, 1e-9);
  EXPECT_LE(state.frameCount(), windowCapacity(model) + 2 * model.framesPerCycle());
  for (std::size_t i = 1; i < state.frames().size(); ++i)
    ASSERT_EQ(state.frames()[i].frame, state.frames()[i - 1].frame + 1);
}

TEST(EndlessViewer, ParameterChangesKeepTheWalkEndless) {
  const GaitModel model = modelWithCycles(2);
  ViewerState state(model, WalkLength::Endless);
  const auto modelRevision = state.modelRevision();
  ASSERT_TRUE(state.setParameter(views::ViewerParameter::StepLength, 0.6));
  EXPECT_GT(state.modelRevision(), modelRevision);
  EXPECT_TRUE(state.endless());
  for (int i = 0; i < 100; ++i)
    state.tick(0.1);
  EXPECT_TRUE(state.playing());
  EXPECT_GT(state.currentFrame().frame, expectedFrameCount(model));
}

TEST(ConfiguredViewer, StopsAtTheConfiguredLastFrame) {
  const GaitModel model = modelWithCycles(2);
  ViewerState state(model, WalkLength::ConfiguredCycles);
  EXPECT_FALSE(state.endless());
  for (int i = 0; i < 100; ++i)
    state.tick(0.1);
  EXPECT_FALSE(state.playing());
  EXPECT_EQ(state.currentFrame().frame, expectedFrameCount(model) - 1);
  EXPECT_EQ(state.frameCount(), expectedFrameCount(model));
  EXPECT_EQ(state.timeRangeText(), "time (frame)");
}

} // namespace
} // namespace gaitscope::testing
