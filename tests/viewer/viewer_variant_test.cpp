// The viewer's timeline reads the facts the solver publishes, never a phase number: with a
// walking model that is not the seed (seven phases of unequal length,
// tests/solver/test_variant/) its window holds whole cycles of that model, an endless walk
// grows by them, a reversal waits for the model's own place to stop and the walk is
// re-simulated to the end of one of its cycles; a parameter change keeps the model.
#include <vector>

#include <gtest/gtest.h>

#include "gaitscope/solver/walk.h"
#include "gaitscope_viewer/viewer_state.h"
#include "gaitscope_viewer/viewer_timeline.h"
#include "seven_phase_variant.h"
#include "viewer_test_support.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;

namespace gaitscope::testing {
namespace {

using test_support::sevenPhaseModel;
using test_support::SevenPhaseVariant;
using views::WalkLength;
using views::WalkTimeline;

int perCycle(const GaitParameters& p) {
  return 6 * p.stepsPerState + SevenPhaseVariant::holdFrames(p);
}

TEST(VariantTimeline, AnEndlessWindowHoldsWholeCyclesOfTheModel) {
  const GaitParameters p;
  const GaitModel model = sevenPhaseModel(p);
  WalkTimeline timeline(model, WalkLength::Endless);
  EXPECT_EQ(timeline.windowCapacity(), WalkTimeline::kWindowCycles * perCycle(p) + 1);
  EXPECT_EQ(timeline.frameCount(), 1 + p.cycles * perCycle(p));
  const auto reference = simulateWalk(sevenPhaseModel([] {
    GaitParameters longer;
    longer.cycles = 30;
    return longer;
  }()));
  int dropped = 0;
  for (int step = 0; step < 20; ++step) {
    dropped += timeline.extendPast(timeline.lastFrame());
    // Grown by whole cycles of the model: the walk ends at the end of one.
    ASSERT_TRUE(timeline.frames().back().cycleEnd);
    ASSERT_LE(timeline.frameCount(), timeline.windowCapacity());
  }
  EXPECT_GT(dropped, 0);
  for (const FrameData& frame : timeline.frames())
    ASSERT_TRUE(sameFrame(frame, reference[static_cast<std::size_t>(frame.frame)]))
        << "frame " << frame.frame;
}

TEST(VariantTimeline, AReversalStopsAtTheModelsPlaceToStopAndWalksOnToACycleEnd) {
  const GaitParameters p;
  const GaitModel model = sevenPhaseModel(p);
  WalkTimeline timeline(model);
  const int at = 5; // in the first phase
  const auto before = std::vector<FrameData>(timeline.frames().begin(), timeline.frames().end());
  ASSERT_EQ(timeline.walkToward(at, -1), WalkTimeline::Outcome::Reversing);
  const auto frames = timeline.frames();
  for (int i = 0; i <= at; ++i)
    ASSERT_TRUE(
        sameFrame(frames[static_cast<std::size_t>(i)], before[static_cast<std::size_t>(i)]));
  // The stop begins after the first phase the model stops after (the pivot on the right,
  // phase 4), not after the seed's State 3.
  int stop = 0;
  for (int i = at; i < timeline.frameCount() && stop == 0; ++i)
    if (!frames[static_cast<std::size_t>(i)].walking())
      stop = i;
  ASSERT_GT(stop, 0);
  const FrameData& last = frames[static_cast<std::size_t>(stop) - 1];
  EXPECT_EQ(model.cycle().phaseOf(last), &model.cycle().phase(4));
  EXPECT_TRUE(model.cycle().phase(4).stopSettles.has_value());
  EXPECT_EQ(last.cyclePercent, model.cycle().phase(4).endPercent);
  // Then it walks the other way, to the end of a cycle of the model.
  EXPECT_EQ(frames.back().direction, -1);
  EXPECT_TRUE(frames.back().cycleEnd);
  EXPECT_EQ(timeline.committedDirection(stop), -1);
}

TEST(VariantViewerState, AParameterChangeKeepsTheModel) {
  const GaitModel model = sevenPhaseModel();
  views::ViewerState state(model);
  ASSERT_TRUE(state.setParameter(views::ViewerParameter::StepLength, 0.6));
  EXPECT_EQ(&state.model().variant(), &model.variant());
  EXPECT_EQ(state.model().parameters().stepLength, 0.6);
  EXPECT_EQ(state.frameCount(), 1 + model.parameters().cycles * perCycle(model.parameters()));
}

} // namespace
} // namespace gaitscope::testing
