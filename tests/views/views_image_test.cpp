// Image regression tests of every view and display mode, one table row each (see
// image_compare.h for the threshold and how to regenerate baselines). They need an X
// display: run under xvfb-run -a -s "-screen 0 1280x1024x24" (scripts/test does).
#include <ostream>
#include <string>

#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkImageDifference.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>

#include "gaitscope_views/atlas_view.h"
#include "gaitscope_views/frame_choice.h"
#include "gaitscope_views/offscreen.h"
#include "image_compare.h"
#include "views_test_support.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;

namespace gaitscope::testing {
namespace {

using views::DisplayMode;
using views::ViewKind;

struct ImageCase {
  const char* name; ///< test name = baseline name
  ViewKind view;
  DisplayMode mode;
  double cyclePercent; ///< frame: the first cycle's frame nearest to this
  int width, height;
};

// 55 %: mid State 4, the right knee straight (singular) and the left leg swinging.
// 8 %: early State 1, the right leg lifting, left knee straight.
const ImageCase kCases[] = {
    {"SkeletonFull", ViewKind::Skeleton, DisplayMode::Full, 55.0, 400, 300},
    {"SkeletonStick", ViewKind::Skeleton, DisplayMode::Stick, 55.0, 400, 300},
    {"SkeletonLegs", ViewKind::Skeleton, DisplayMode::Legs, 55.0, 400, 300},
    {"GaitChart", ViewKind::Chart, DisplayMode::Full, 55.0, 400, 300},
    {"DetJField", ViewKind::DetJ, DisplayMode::Full, 8.0, 400, 300},
    {"WorkspaceMap", ViewKind::Workspace, DisplayMode::Full, 55.0, 400, 300},
    {"DashboardFull", ViewKind::Dashboard, DisplayMode::Full, 55.0, 960, 540},
    {"DashboardLegs", ViewKind::Dashboard, DisplayMode::Legs, 8.0, 960, 540},
    // Legible at every size: the smallest and a large window (fonts follow the height).
    {"DashboardSmall", ViewKind::Dashboard, DisplayMode::Full, 55.0, 640, 400},
    {"DashboardLarge", ViewKind::Dashboard, DisplayMode::Full, 55.0, 1920, 1080},
};

// Test listings show the case name, not the struct's bytes.
void PrintTo(const ImageCase& c, std::ostream* out) {
  *out << c.name;
}

class ViewImage : public ::testing::TestWithParam<ImageCase> {};

TEST_P(ViewImage, MatchesBaseline) {
  const ImageCase& c = GetParam();
  std::string why;
  ASSERT_TRUE(views::displayAvailable(&why))
      << "image tests need an X display (" << why
      << "); run under xvfb-run -a -s \"-screen 0 1280x1024x24\"";
  const DefaultWalk& walk = defaultWalk();
  const auto frame = views::frameAtCyclePercent(walk.frames, c.cyclePercent);
  ASSERT_TRUE(frame.has_value());
  views::OffscreenScene scene(c.view, walk.frames, walk.model, c.width, c.height);
  scene.setDisplayMode(c.mode);
  scene.setFrame(*frame);
  const auto image = scene.capture();
  int size[3];
  image->GetDimensions(size);
  ASSERT_EQ(size[0], c.width);
  ASSERT_EQ(size[1], c.height);
  EXPECT_TRUE(matchesBaseline(image, c.name));
}

INSTANTIATE_TEST_SUITE_P(Views, ViewImage, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<ImageCase>& info) {
                           return std::string(info.param.name);
                         });

// The chart, the det J field and the workspace map paint their static layer once per
// content and size change, then restore it from a snapshot with only the cursor or markers
// drawn live (viewport_snapshot.h). A scene that has already shown earlier frames must still
// match the same baselines as a first render.
class ViewImageAnimated : public ::testing::TestWithParam<ImageCase> {};

TEST_P(ViewImageAnimated, MatchesBaselineFromTheSnapshot) {
  const ImageCase& c = GetParam();
  std::string why;
  ASSERT_TRUE(views::displayAvailable(&why)) << "needs an X display (" << why << ")";
  const DefaultWalk& walk = defaultWalk();
  const auto frame = views::frameAtCyclePercent(walk.frames, c.cyclePercent);
  ASSERT_TRUE(frame.has_value());
  ASSERT_GE(*frame, 3);
  ASSERT_EQ(walk.frames[*frame - 3].cycle, walk.frames[*frame].cycle);
  views::OffscreenScene scene(c.view, walk.frames, walk.model, c.width, c.height);
  scene.setDisplayMode(c.mode);
  for (int earlier : {*frame - 3, *frame - 1}) { // paints live and snapshots, then restores
    scene.setFrame(earlier);
    scene.window()->Render();
  }
  scene.setFrame(*frame);
  EXPECT_TRUE(matchesBaseline(scene.capture(), c.name));
}

const ImageCase kSnapshotCases[] = {kCases[3], kCases[4], kCases[5],
                                    kCases[6], kCases[7], kCases[8]};
INSTANTIATE_TEST_SUITE_P(Views, ViewImageAnimated, ::testing::ValuesIn(kSnapshotCases),
                         [](const ::testing::TestParamInfo<ImageCase>& info) {
                           return std::string(info.param.name);
                         });

// A threshold change after the snapshot repaints the band: the image equals a fresh view
// built at that threshold, and differs from the view at the old threshold.
class SnapshotThreshold : public ::testing::TestWithParam<ViewKind> {};

TEST_P(SnapshotThreshold, FollowsAThresholdChange) {
  const ViewKind kind = GetParam();
  std::string why;
  ASSERT_TRUE(views::displayAvailable(&why)) << "needs an X display (" << why << ")";
  const DefaultWalk& walk = defaultWalk();
  const auto frame = views::frameAtCyclePercent(walk.frames, 55.0);
  ASSERT_TRUE(frame.has_value());
  const double wider = 5.0 * walk.model.singularThreshold();
  views::OffscreenScene animated(kind, walk.frames, walk.model, 400, 300);
  animated.setFrame(*frame - 1);
  animated.window()->Render();
  animated.window()->Render(); // now drawn from the snapshot
  animated.setSingularThreshold(wider);
  animated.setFrame(*frame);
  animated.window()->Render(); // repainted at the new threshold, new snapshot
  const auto fromSnapshot = animated.capture();
  views::OffscreenScene fresh(kind, walk.frames, walk.model, 400, 300);
  fresh.setSingularThreshold(wider);
  fresh.setFrame(*frame);
  const auto live = fresh.capture();
  vtkNew<vtkImageDifference> difference;
  difference->SetInputData(fromSnapshot);
  difference->SetImageData(live);
  difference->SetThreshold(kChannelTolerance);
  difference->Update();
  EXPECT_LE(difference->GetThresholdedError(), kMaxThresholdedError);
  // And the wider band really changed the picture.
  views::OffscreenScene regular(kind, walk.frames, walk.model, 400, 300);
  regular.setFrame(*frame);
  vtkNew<vtkImageDifference> changed;
  changed->SetInputData(regular.capture());
  changed->SetImageData(live);
  changed->SetThreshold(kChannelTolerance);
  changed->Update();
  EXPECT_GT(changed->GetThresholdedError(), kMaxThresholdedError);
}

INSTANTIATE_TEST_SUITE_P(Views, SnapshotThreshold,
                         ::testing::Values(ViewKind::Chart, ViewKind::DetJ, ViewKind::Workspace),
                         [](const ::testing::TestParamInfo<ViewKind>& info) {
                           return std::string(views::toString(info.param));
                         });

} // namespace
} // namespace gaitscope::testing

namespace gaitscope::testing {
namespace {

// The atlas heat map: the paper solver's atlas (grey infeasible cells with the boundary,
// crossed cells whose walk stopped, a colour bar in metres), the base configuration ringed.
TEST(AtlasImage, HeatMapMatchesBaseline) {
  std::string why;
  ASSERT_TRUE(views::displayAvailable(&why)) << "needs an X display (" << why << ")";
  const AtlasTable& atlas = paperAtlas();
  views::OffscreenScene scene(atlas, "legs.max.max_stance_slip_m", {}, 600, 450);
  scene.find<views::AtlasView>()->setCurrentParameters(atlas.grid.base());
  ASSERT_TRUE(scene.find<views::AtlasView>()->markerVisible());
  EXPECT_TRUE(matchesBaseline(scene.capture(), "AtlasHeatMap"));
}

} // namespace
} // namespace gaitscope::testing
