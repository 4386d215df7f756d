// The normative chart and the Movement Analysis Profile legible at every size: from 640×400
// to 3840×2160 no two texts overlap, each stays inside the window, the legends sit outside the
// plot areas, the title keeps the class and the GPS (it used to lose ", sagittal GPS" at
// 720×560), the note of a walk without strides sits above the panels (it used to be drawn
// over the thigh panel), and the title's font is the other views' at the same size. The map's
// bars are in proportion to their scores. Needs an X display (xvfb-run).
#include <array>
#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <vtkCoordinate.h>
#include <vtkImageData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "gaitscope/analysis/metrics.h"
#include "gaitscope/io/data_paths.h"
#include "gaitscope_views/dashboard.h"
#include "gaitscope_views/frame_choice.h"
#include "gaitscope_views/gait_chart.h"
#include "gaitscope_views/movement_profile_view.h"
#include "gaitscope_views/normative_chart.h"
#include "gaitscope_views/offscreen.h"
#include "image_compare.h"
#include "views_layout_support.h"
#include "views_test_support.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;

namespace gaitscope::testing {
namespace {

using views::NormativePanel;

Box box(const std::string& what, const std::array<double, 4>& r) {
  return {what, r[0], r[1], r[2], r[3]};
}

std::vector<Box> textBoxes(const std::vector<vtkTextActor*>& texts, vtkRenderer* renderer) {
  std::vector<Box> out;
  for (vtkTextActor* text : texts)
    if (text->GetInput() && *text->GetInput())
      out.push_back(textBox(text, renderer));
  return out;
}

void expectApart(const std::vector<Box>& boxes, const Box& window) {
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    EXPECT_TRUE(boxes[i].inside(window)) << boxes[i];
    for (std::size_t j = i + 1; j < boxes.size(); ++j)
      EXPECT_FALSE(boxes[i].overlaps(boxes[j])) << boxes[i] << " overlaps " << boxes[j];
  }
}

RealismReport realismOf(const GaitModel& model, const std::vector<FrameData>& frames) {
  return computeRealism(io::loadDefaultNormativeReference(), frames,
                        computeMetrics(model, frames).speed, model.legLength());
}

const RealismReport& defaultRealism() {
  static const RealismReport report = realismOf(defaultWalk().model, defaultWalk().frames);
  return report;
}

constexpr std::array<std::array<int, 2>, 5> kSizes = {
    {{640, 400}, {720, 560}, {1280, 720}, {1920, 1080}, {3840, 2160}}};

class NormativeLayout : public ::testing::TestWithParam<std::array<int, 2>> {};

TEST_P(NormativeLayout, LegendsOutsideThePlotsTitleWholeFontsInProportion) {
  ASSERT_TRUE(displayAvailableForTests());
  const auto [width, height] = GetParam();
  const DefaultWalk& walk = defaultWalk();
  views::SceneOptions options;
  options.normative = &defaultRealism();
  views::OffscreenScene scene(views::ViewKind::Chart, walk.frames, walk.model, width, height,
                              options);
  scene.setFrame(*views::frameAtCyclePercent(walk.frames, 55.0));
  scene.capture();
  const views::NormativeChart& chart = *scene.find<views::NormativeChart>();
  const std::vector<vtkTextActor*> texts = chart.textActors();
  const std::string title = texts[0]->GetInput();
  EXPECT_NE(title.find("\"free\""), std::string::npos) << title;
  EXPECT_NE(title.find("GPS"), std::string::npos) << title;
  std::vector<Box> boxes = textBoxes(texts, chart.renderer());
  const Box titleBox = boxes[0];
  for (const NormativePanel panel : {NormativePanel::Thigh, NormativePanel::Knee}) {
    const Box plot = box("plot", chart.plotAreaPixels(panel));
    const Box legend = box("legend", chart.legendAreaPixels(panel));
    EXPECT_GT(plot.x1 - plot.x0, 0.4 * width) << "the plot shrank";
    EXPECT_GE(legend.x0, plot.x1) << legend << " is not right of " << plot;
    EXPECT_GE(titleBox.y0, chart.panelRectPixels(panel)[3] - 0.5) << "title over a panel";
    EXPECT_LE(legend.x1, width + 0.5);
  }
  expectApart(boxes, {"window", 0, double(width), 0, double(height)});
  // The same title font as the gait chart at this size.
  views::OffscreenScene gait(views::ViewKind::Chart, walk.frames, walk.model, width, height);
  gait.capture();
  EXPECT_EQ(texts[0]->GetTextProperty()->GetFontSize(),
            gait.find<views::GaitChart>()->textActors()[0]->GetTextProperty()->GetFontSize());
}

INSTANTIATE_TEST_SUITE_P(Views, NormativeLayout, ::testing::ValuesIn(kSizes),
                         [](const ::testing::TestParamInfo<std::array<int, 2>>& info) {
                           return std::to_string(info.param[0]) + "x" +
                                  std::to_string(info.param[1]);
                         });

TEST(NormativeLayout, TheNoteOfAWalkWithoutStridesSitsAboveThePanels) {
  ASSERT_TRUE(displayAvailableForTests());
  GaitParameters parameters;
  parameters.cycles = 1;
  const GaitModel model(parameters);
  const std::vector<FrameData> frames = simulateWalk(model);
  const RealismReport report = realismOf(model, frames);
  views::SceneOptions options;
  options.normative = &report;
  views::OffscreenScene scene(views::ViewKind::Chart, frames, model, 640, 400, options);
  scene.capture();
  const views::NormativeChart& chart = *scene.find<views::NormativeChart>();
  const Box note = textBox(chart.textActors()[1], chart.renderer());
  EXPECT_NE(note.what.find("no complete stride"), std::string::npos) << note.what;
  EXPECT_GE(note.y0, chart.panelRectPixels(NormativePanel::Thigh)[3] - 0.5) << note;
}

class ProfileLayout : public ::testing::TestWithParam<std::array<int, 2>> {};

TEST_P(ProfileLayout, BarsInProportionLegendOutsideNoOverlaps) {
  ASSERT_TRUE(displayAvailableForTests());
  const auto [width, height] = GetParam();
  const DefaultWalk& walk = defaultWalk();
  views::SceneOptions options;
  options.normative = &defaultRealism();
  views::OffscreenScene scene(views::ViewKind::Map, walk.frames, walk.model, width, height,
                              options);
  scene.capture();
  const views::MovementProfileView& map = *scene.find<views::MovementProfileView>();
  const auto plot = map.plotArea();
  const double pixelsPerDeg = (plot[3] - plot[2]) / map.scaleTopDeg();
  const MovementProfile& profile = map.profile();
  for (std::size_t b = 0; b < profile.bars.size(); ++b) {
    const auto bar = map.barRect(b);
    ASSERT_TRUE(std::isfinite(profile.bars[b].scoreDeg));
    EXPECT_NEAR(bar[3] - bar[2], profile.bars[b].scoreDeg * pixelsPerDeg, 1e-6) << b;
    EXPECT_LE(profile.bars[b].typicalDeg + kGpsMcidDeg, map.scaleTopDeg()) << b;
    EXPECT_GE(bar[0], plot[0]);
    EXPECT_LE(bar[1], plot[1]);
  }
  EXPECT_GE(map.legendBox()[0], plot[1]) << "the legend is outside the plot";
  std::vector<Box> boxes = textBoxes(map.textActors(), map.renderer());
  ASSERT_GE(boxes.size(), 20u);
  expectApart(boxes, {"window", 0, double(width), 0, double(height)});
}

INSTANTIATE_TEST_SUITE_P(Views, ProfileLayout, ::testing::ValuesIn(kSizes),
                         [](const ::testing::TestParamInfo<std::array<int, 2>>& info) {
                           return std::to_string(info.param[0]) + "x" +
                                  std::to_string(info.param[1]);
                         });

TEST(ProfileImage, MatchesBaseline) {
  ASSERT_TRUE(displayAvailableForTests());
  const DefaultWalk& walk = defaultWalk();
  views::SceneOptions options;
  options.normative = &defaultRealism();
  views::OffscreenScene scene(views::ViewKind::Map, walk.frames, walk.model, 640, 400, options);
  EXPECT_TRUE(matchesBaseline(scene.capture(), "MovementProfile"));
}

TEST(ProfileView, NeedsTheRealismAnalysis) {
  ASSERT_TRUE(displayAvailableForTests());
  const DefaultWalk& walk = defaultWalk();
  EXPECT_THROW(views::OffscreenScene(views::ViewKind::Map, walk.frames, walk.model, 640, 400),
               std::invalid_argument);
}

} // namespace
} // namespace gaitscope::testing

namespace gaitscope::testing {
namespace {

// The dashboard's panel: its knee legend used to cover 0–15 % of the curves.
TEST(NormativeLayout, InTheDashboardTheLegendsStayRightOfThePlots) {
  ASSERT_TRUE(displayAvailableForTests());
  const DefaultWalk& walk = defaultWalk();
  views::SceneOptions options;
  options.normative = &defaultRealism();
  for (const auto& [width, height] : {std::array{640, 400}, std::array{1280, 720}}) {
    views::OffscreenScene scene(views::ViewKind::Dashboard, walk.frames, walk.model, width, height,
                                options);
    scene.capture();
    const views::NormativeChart& chart = *scene.find<views::NormativeChart>();
    for (const NormativePanel panel : {NormativePanel::Thigh, NormativePanel::Knee}) {
      const Box plot = box("plot", chart.plotAreaPixels(panel));
      const Box legend = box("legend", chart.legendAreaPixels(panel));
      EXPECT_GT(plot.x1, plot.x0) << width << "x" << height;
      EXPECT_GE(legend.x0, plot.x1)
          << legend << " is not right of " << plot << " at " << width << "x" << height;
    }
  }
}

} // namespace
} // namespace gaitscope::testing
