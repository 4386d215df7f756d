// The endless viewer walk (gaitscope view's default): it plays past the configured frames,
// keeps a bounded moving window, is the same walk as a long simulateWalk, and reversals
// still keep the past once the window has moved. The configured length stops as before.
#include <algorithm>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "atlas_support.h"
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

// Once the window has moved, every number the viewer shows is the frame number since the
// start (FrameData::frame), as the header, slider and inspector show it, not an index into
// the window.
TEST(EndlessViewer, MessagesGiveFrameNumbersNotWindowIndices) {
  const GaitModel model = modelWithCycles(3);
  ViewerState state(model, WalkLength::Endless);
  for (int i = 0; i < 120; ++i) // 12 s: more than the 10-cycle window
    state.tick(0.1);
  ASSERT_GT(state.firstFrameNumber(), 0);
  state.setPlaying(false);
  for (const char* key : {"bracketright", "bracketleft"}) {
    ASSERT_TRUE(key == std::string("bracketright") ? state.jumpToNextBandEntry()
                                                   : state.jumpToPreviousBandEntry());
    const std::string expected = "frame " + std::to_string(state.currentFrame().frame) + ":";
    EXPECT_EQ(state.message().rfind(expected, 0), 0u) << state.message();
    EXPECT_NE(state.currentFrame().frame, state.frame()) << "index and number differ here";
  }
  // Nothing before the window's first entry: the message names the frame on display.
  while (state.jumpToPreviousBandEntry()) {
  }
  EXPECT_NE(state.message().find("before frame " + std::to_string(state.currentFrame().frame)),
            std::string::npos)
      << state.message();
  // A recomputed endless walk has no length to give: it walks on.
  ASSERT_TRUE(state.setParameter(views::ViewerParameter::ThetaMax, 25.0));
  EXPECT_NE(state.message().find("walk recomputed (walking on from frame " +
                                 std::to_string(state.currentFrame().frame) + ")"),
            std::string::npos)
      << state.message();
  EXPECT_EQ(state.message().find(" frames)"), std::string::npos) << state.message();
}

// A click on an atlas cell keeps the walk's length: the endless walk walks on with the
// cell's parameters (it used to become the cell's 3-cycle walk and stop after 3.24 s); a
// --cycles walk keeps its cycles.
TEST(EndlessViewer, AnAtlasCellKeepsTheWalkEndless) {
  GaitParameters base;
  base.cycles = 3;
  const auto atlas = std::make_shared<const AtlasTable>(
      computeAtlas(base, {"theta_max_deg=20:30:2", "step_length=0.6:0.6:1"}));
  ViewerState state(GaitModel(base), WalkLength::Endless);
  state.attachAtlas(atlas, kDefaultAtlasMetric);
  ASSERT_TRUE(state.loadAtlasCell(1));
  EXPECT_TRUE(state.endless());
  EXPECT_EQ(state.model().parameters().thetaMaxDeg, 30.0);
  EXPECT_NE(state.message().find("(walking on from frame 0)"), std::string::npos)
      << state.message();
  for (int i = 0; i < 60; ++i) // 6 s: past the cell's 3 cycles (325 frames)
    state.tick(0.1);
  EXPECT_TRUE(state.playing());
  EXPECT_EQ(state.currentFrame().frame, 600);

  ViewerState bounded(modelWithCycles(2), WalkLength::ConfiguredCycles);
  bounded.attachAtlas(atlas, kDefaultAtlasMetric);
  ASSERT_TRUE(bounded.loadAtlasCell(0));
  EXPECT_FALSE(bounded.endless());
  EXPECT_EQ(bounded.model().parameters().cycles, 2) << "--cycles, not the atlas's base";
  EXPECT_EQ(bounded.frameCount(), expectedFrameCount(modelWithCycles(2)));
  const std::string frames = std::to_string(bounded.frameCount()) + " frames)";
  EXPECT_NE(bounded.message().find(frames), std::string::npos) << bounded.message();

  // An atlas over cycles gives each cell its own length.
  const auto overCycles = std::make_shared<const AtlasTable>(computeAtlas(base, {"cycles=1:2:2"}));
  ViewerState swept(GaitModel(base), WalkLength::Endless);
  swept.attachAtlas(overCycles, kDefaultAtlasMetric);
  ASSERT_TRUE(swept.loadAtlasCell(0));
  EXPECT_FALSE(swept.endless());
  EXPECT_EQ(swept.model().parameters().cycles, 1);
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

TEST(EndlessViewer, AnExtendedWalkPlaysOnInItsWindowAndTurnsOnAReversal) {
  GaitParameters parameters;
  parameters.model = "extended";
  parameters.cycles = 2;
  const GaitModel model(parameters);
  ViewerState state(model, WalkLength::Endless);
  for (int i = 0; i < 300; ++i) // 30 s: the window moves on by the model's cycle ends
    state.tick(0.1);
  EXPECT_EQ(state.currentFrame().frame, 3000);
  EXPECT_LE(state.frameCount(), windowCapacity(model));
  EXPECT_GT(state.firstFrameNumber(), 0);
  parameters.cycles = 40;
  const auto reference = simulateWalk(GaitModel(parameters));
  ASSERT_GT(static_cast<int>(reference.size()), state.frames().back().frame);
  for (const FrameData& frame : state.frames())
    ASSERT_TRUE(sameFrame(frame, reference[static_cast<std::size_t>(frame.frame)]))
        << "frame " << frame.frame;
  state.handleKey("Left");
  for (int i = 0; i < 100; ++i)
    state.tick(0.1);
  EXPECT_EQ(state.currentFrame().direction, -1);
  EXPECT_NEAR(state.currentFrame().heading, std::numbers::pi, 1e-9);
}

} // namespace
} // namespace gaitscope::testing
