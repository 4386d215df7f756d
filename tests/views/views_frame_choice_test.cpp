// The frames a picture needs (frame_choice.h): the walk run only as far as a render must,
// checked against the same choices made on the whole walk's frames.
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "gaitscope/solver/walk.h"
#include "gaitscope_views/dashboard.h"
#include "gaitscope_views/frame_choice.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;

namespace gaitscope::views {
namespace {

struct Walk {
  const char* name;
  GaitModel model;
};

std::vector<Walk> walks() {
  GaitParameters turning;
  turning.cycles = 3;
  turning.reverseAtCycle = 1; // a State-0 stretch (stop, turn) between walking cycles
  GaitParameters longStates;
  longStates.cycles = 2;
  longStates.stepsPerState = 24;
  GaitParameters paper;
  paper.cycles = 2;
  paper.solver = SolverMode::Paper;
  return {{"default", GaitModel(GaitParameters{})},
          {"turning", GaitModel(turning)},
          {"long states", GaitModel(longStates)},
          {"paper solver", GaitModel(paper)}};
}

bool sameFrame(const FrameData& a, const FrameData& b) {
  return a.frame == b.frame && a.time == b.time && a.state == b.state && a.cycle == b.cycle &&
         a.joints == b.joints;
}

int walkingFramesOf(const std::vector<FrameData>& frames, int cycle) {
  int count = 0;
  for (const FrameData& f : frames)
    count += f.state != 0 && f.cycle == cycle ? 1 : 0;
  return count;
}

TEST(FramesForPicture, HoldsTheWalkUpToTheFrameAndTheChartsWholeCycleAndNothingMore) {
  for (const Walk& walk : walks()) {
    SCOPED_TRACE(walk.name);
    const std::vector<FrameData> all = simulateWalk(walk.model);
    for (int k = 0; k < static_cast<int>(all.size()); ++k) {
      SCOPED_TRACE(k);
      const std::vector<FrameData> prefix = framesForPicture(walk.model, k);
      ASSERT_GE(prefix.size(), static_cast<std::size_t>(k) + 1);
      ASSERT_LE(prefix.size(), all.size());
      for (std::size_t i = 0; i < prefix.size(); ++i)
        ASSERT_TRUE(sameFrame(prefix[i], all[i])) << "frame " << i;
      const int cycle = chartCycleAt(all, k);
      EXPECT_EQ(chartCycleAt(prefix, k), cycle);
      EXPECT_EQ(walkingFramesOf(prefix, cycle), walkingFramesOf(all, cycle));
      // The last frame kept is the shown one or the chart cycle's last walking frame.
      const FrameData& last = prefix.back();
      EXPECT_TRUE(static_cast<int>(prefix.size()) == k + 1 ||
                  (last.state != 0 && last.cycle == cycle))
          << "kept up to frame " << last.frame;
    }
    EXPECT_THROW(framesForPicture(walk.model, static_cast<int>(all.size())), std::out_of_range);
    EXPECT_THROW(framesForPicture(walk.model, -1), std::out_of_range);
  }
}

TEST(FramesForPicture, ALongerWalkGivesTheSameFramesForAnEarlyPicture) {
  GaitParameters shortWalk, longWalk;
  shortWalk.cycles = 3;
  longWalk.cycles = 1000000; // never run to its end
  for (int k : {0, 40, 150}) {
    const auto a = framesForPicture(GaitModel(shortWalk), k);
    const auto b = framesForPicture(GaitModel(longWalk), k);
    ASSERT_EQ(a.size(), b.size()) << k;
    for (std::size_t i = 0; i < a.size(); ++i)
      EXPECT_TRUE(sameFrame(a[i], b[i])) << k << ", frame " << i;
  }
}

TEST(FrameChoiceOnTheModel, AgreesWithTheChoiceOnTheWholeWalk) {
  for (const Walk& walk : walks()) {
    SCOPED_TRACE(walk.name);
    const std::vector<FrameData> all = simulateWalk(walk.model);
    for (double threshold : {0.1, 0.3, 1e-9, 2.0})
      EXPECT_EQ(firstSingularEntryFrame(walk.model, threshold),
                firstSingularEntryFrame(all, threshold))
          << threshold;
    for (double percent : {0.0, 12.5, 50.0, 83.3, 100.0})
      EXPECT_EQ(frameAtCyclePercent(walk.model, percent), frameAtCyclePercent(all, percent))
          << percent;
  }
}

TEST(FramesForPicture, TheDashboardHeaderCountsTheWholeWalk) {
  const GaitModel model{GaitParameters{}};
  const std::vector<FrameData> prefix = framesForPicture(model, 10);
  Dashboard dashboard(prefix, model);
  dashboard.setFrame(10);
  EXPECT_NE(dashboard.headerText().find("frame 10 / " + std::to_string(prefix.size() - 1)),
            std::string::npos)
      << dashboard.headerText();
  dashboard.setWalkFrameCount(expectedFrameCount(model));
  EXPECT_NE(dashboard.headerText().find("frame 10 / 324"), std::string::npos)
      << dashboard.headerText();
}

} // namespace
} // namespace gaitscope::views
