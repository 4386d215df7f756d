// Legible at every size: in the dashboard at 640×400, 960×540, 1280×720 and 1920×1080 no two
// pieces of text overlap, every text lies inside its own viewport (nothing clipped), the
// chart's legend is outside its plot area, and font sizes grow with the window. Boxes are
// measured from the rendered layout (vtkTextActor::GetBoundingBox, the atlas quads, the
// chart's laid-out legend). Needs an X display (xvfb-run).
#include <algorithm>
#include <array>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <vtkActor2D.h>
#include <vtkCoordinate.h>
#include <vtkMapper2D.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "gaitscope_views/dashboard.h"
#include "gaitscope_views/detj_field_view.h"
#include "gaitscope_views/frame_choice.h"
#include "gaitscope_views/gait_chart.h"
#include "gaitscope_views/offscreen.h"
#include "gaitscope_views/skeleton_view.h"
#include "gaitscope_views/workspace_view.h"
#include "views_layout_support.h"
#include "views_test_support.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;

namespace gaitscope::testing {
namespace {

Box viewportBox(vtkRenderer* renderer) {
  const int* origin = renderer->GetOrigin();
  const int* size = renderer->GetSize();
  return {"viewport", static_cast<double>(origin[0]), static_cast<double>(origin[0] + size[0]),
          static_cast<double>(origin[1]), static_cast<double>(origin[1] + size[1])};
}

/// The renderer of the window that holds `prop`.
vtkRenderer* rendererOf(vtkRenderWindow* window, vtkProp* prop) {
  vtkRendererCollection* renderers = window->GetRenderers();
  renderers->InitTraversal();
  while (vtkRenderer* renderer = renderers->GetNextItem())
    if (renderer->HasViewProp(prop))
      return renderer;
  return nullptr;
}

struct Layout {
  std::vector<Box> texts;
  std::vector<std::pair<Box, Box>> textAndViewport;
  Box chartPlot{}, chartLegend{};
  int titleFont = 0;
};

Layout measure(views::OffscreenScene& scene) {
  Layout layout;
  vtkRenderWindow* window = scene.window();
  const views::Dashboard& dashboard = *scene.find<views::Dashboard>();
  for (vtkTextActor* text : dashboard.textActors()) {
    const char* input = text->GetInput();
    // (Not by visibility: a snapshot hides the static layer's props between its paints.)
    if (!input || !*input)
      continue;
    vtkRenderer* renderer = rendererOf(window, text);
    EXPECT_NE(renderer, nullptr) << input;
    if (!renderer)
      continue;
    const Box local = textBox(text, renderer);
    const int* origin = renderer->GetOrigin();
    const Box b{input, origin[0] + local.x0, origin[0] + local.x1, origin[1] + local.y0,
                origin[1] + local.y1};
    layout.texts.push_back(b);
    layout.textAndViewport.emplace_back(b, viewportBox(renderer));
  }
  for (const auto& [actor, renderer] : dashboard.atlasTextActors()) {
    auto* quads = vtkPolyDataMapper2D::SafeDownCast(actor->GetMapper())->GetInput();
    if (quads->GetNumberOfPoints() == 0)
      continue;
    double bounds[6];
    quads->GetBounds(bounds);
    const int* anchor = actor->GetPositionCoordinate()->GetComputedViewportValue(renderer);
    const int* origin = renderer->GetOrigin();
    const Box b{"atlas text", origin[0] + anchor[0] + bounds[0], origin[0] + anchor[0] + bounds[1],
                origin[1] + anchor[1] + bounds[2], origin[1] + anchor[1] + bounds[3]};
    layout.texts.push_back(b);
    layout.textAndViewport.emplace_back(b, viewportBox(renderer));
  }
  vtkRenderer* chart = dashboard.chart()->renderer();
  const int* origin = chart->GetOrigin();
  const auto plot = dashboard.chart()->plotAreaPixels();
  const auto legend = dashboard.chart()->legendAreaPixels();
  layout.chartPlot = {"chart plot", origin[0] + plot[0], origin[0] + plot[1], origin[1] + plot[2],
                      origin[1] + plot[3]};
  layout.chartLegend = {"chart legend", origin[0] + legend[0], origin[0] + legend[1],
                        origin[1] + legend[2], origin[1] + legend[3]};
  layout.texts.push_back(layout.chartLegend);
  layout.textAndViewport.emplace_back(layout.chartLegend, viewportBox(chart));
  return layout;
}

class DashboardLayout : public ::testing::TestWithParam<std::array<int, 2>> {};

TEST_P(DashboardLayout, NoTextOverlapsAnotherOrLeavesItsViewport) {
  const auto [width, height] = GetParam();
  std::string why;
  ASSERT_TRUE(views::displayAvailable(&why)) << "needs an X display (" << why << ")";
  const DefaultWalk& walk = defaultWalk();
  views::OffscreenScene scene(views::ViewKind::Dashboard, walk.frames, walk.model, width, height);
  // A frame with long numbers in the header and a singular leg in the readout.
  scene.setFrame(*views::frameAtCyclePercent(walk.frames, 55.0));
  scene.capture();
  const Layout layout = measure(scene);
  ASSERT_GT(layout.texts.size(), 40u); // titles, notes, axes, legends, readouts
  for (std::size_t i = 0; i < layout.texts.size(); ++i)
    for (std::size_t j = i + 1; j < layout.texts.size(); ++j)
      EXPECT_FALSE(layout.texts[i].overlaps(layout.texts[j]))
          << layout.texts[i] << " overlaps " << layout.texts[j];
  for (const auto& [text, viewport] : layout.textAndViewport)
    EXPECT_TRUE(text.inside(viewport)) << text << " leaves its viewport " << viewport;
  EXPECT_GT(layout.chartPlot.x1 - layout.chartPlot.x0, 0.25 * width / 2) << "the plot shrank";
  EXPECT_GT(layout.chartLegend.x1 - layout.chartLegend.x0, 30.0) << "no legend measured";
  EXPECT_GT(layout.chartLegend.y1 - layout.chartLegend.y0, 30.0) << "no legend measured";
  EXPECT_FALSE(layout.chartLegend.overlaps(layout.chartPlot))
      << layout.chartLegend << " overlaps " << layout.chartPlot;
}

INSTANTIATE_TEST_SUITE_P(Views, DashboardLayout,
                         ::testing::Values(std::array{640, 400}, std::array{960, 540},
                                           std::array{1280, 720}, std::array{1920, 1080}),
                         [](const ::testing::TestParamInfo<std::array<int, 2>>& info) {
                           return std::to_string(info.param[0]) + "x" +
                                  std::to_string(info.param[1]);
                         });

/// The largest font in the dashboard (its titles) after a render at `width` × `height`.
int titleFontSize(int width, int height) {
  const DefaultWalk& walk = defaultWalk();
  views::OffscreenScene scene(views::ViewKind::Dashboard, walk.frames, walk.model, width, height);
  scene.capture();
  int size = 0;
  for (vtkTextActor* text : scene.view().textActors())
    size = std::max(size, text->GetTextProperty()->GetFontSize());
  return size;
}

TEST(DashboardLayout, FontsGrowWithTheWindowAndKeepAFloor) {
  std::string why;
  ASSERT_TRUE(views::displayAvailable(&why)) << "needs an X display (" << why << ")";
  const int small = titleFontSize(640, 400), medium = titleFontSize(1280, 720),
            large = titleFontSize(1920, 1080);
  EXPECT_GE(small, 10); // the floor
  EXPECT_LT(small, medium);
  EXPECT_LT(medium, large);
  // In proportion to the height above the floor: 1080/720 = 1.5.
  EXPECT_NEAR(static_cast<double>(large) / medium, 1.5, 0.1);
}

// The single views at the image tests' size and at a narrow, tall size: the same rules.
void expectTextInsideWithoutOverlaps(views::ViewKind kind, const GaitModel& model,
                                     const std::vector<FrameData>& frames) {
  for (const auto& [width, height] : {std::array{400, 300}, std::array{640, 480}}) {
    views::OffscreenScene scene(kind, frames, model, width, height);
    scene.setFrame(*views::frameAtCyclePercent(frames, 55.0));
    scene.capture();
    const std::vector<vtkTextActor*> texts = scene.view().textActors();
    std::vector<Box> boxes;
    for (vtkTextActor* text : texts) {
      if (!text->GetInput() || !*text->GetInput())
        continue;
      boxes.push_back(textBox(text, rendererOf(scene.window(), text)));
    }
    const Box window{"window", 0.0, static_cast<double>(width), 0.0, static_cast<double>(height)};
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      EXPECT_TRUE(boxes[i].inside(window)) << boxes[i] << " at " << width << "x" << height;
      for (std::size_t j = i + 1; j < boxes.size(); ++j)
        EXPECT_FALSE(boxes[i].overlaps(boxes[j]))
            << boxes[i] << " overlaps " << boxes[j] << " at " << width << "x" << height;
    }
  }
}

class SingleViewLayout : public ::testing::TestWithParam<views::ViewKind> {};

TEST_P(SingleViewLayout, TextStaysInsideTheWindowWithoutOverlaps) {
  std::string why;
  ASSERT_TRUE(views::displayAvailable(&why)) << "needs an X display (" << why << ")";
  expectTextInsideWithoutOverlaps(GetParam(), defaultWalk().model, defaultWalk().frames);
}

// A wider walk widens the det J field (θ to ±100°): its axis titles still fit (they used
// to be clipped at the left edge).
TEST(SingleViewLayout, WideDetJFieldKeepsItsAxisTitles) {
  std::string why;
  ASSERT_TRUE(views::displayAvailable(&why)) << "needs an X display (" << why << ")";
  GaitParameters parameters;
  parameters.thetaMaxDeg = 80.0;
  const GaitModel model(parameters);
  const auto frames = simulateWalk(model);
  expectTextInsideWithoutOverlaps(views::ViewKind::DetJ, model, frames);
}

INSTANTIATE_TEST_SUITE_P(Views, SingleViewLayout,
                         ::testing::Values(views::ViewKind::Skeleton, views::ViewKind::Chart,
                                           views::ViewKind::DetJ, views::ViewKind::Workspace),
                         [](const ::testing::TestParamInfo<views::ViewKind>& info) {
                           return std::string(views::toString(info.param));
                         });

} // namespace
} // namespace gaitscope::testing
