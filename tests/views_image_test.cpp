// Image regression tests of every view and display mode, one table row each (see
// image_compare.h for the threshold and how to regenerate baselines). They need an X
// display: run under xvfb-run -a -s "-screen 0 1280x1024x24" (scripts/test does).
#include <ostream>
#include <string>

#include <gtest/gtest.h>

#include <vtkImageData.h>

#include "gaitscope_views/frame_choice.h"
#include "gaitscope_views/offscreen.h"
#include "image_compare.h"
#include "views_test_support.h"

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

} // namespace
} // namespace gaitscope::testing
