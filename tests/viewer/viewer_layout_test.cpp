// The viewer legible at every window size, 800x600 to 3840x2160 (offscreen under Xvfb): the
// help is an opaque panel of its own sized to its text; with an atlas, the panel's texts
// stay inside it without overlapping, and a long inspector text (an infeasible cell's
// problem) is wrapped inside the strip. The 's' screenshot is reported on standard error.
#include <array>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <vtkCommand.h>
#include <vtkCoordinate.h>
#include <vtkImageData.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>

#include "atlas_support.h"
#include "gaitscope_viewer/viewer_window.h"
#include "gaitscope_views/atlas_view.h"
#include "gaitscope_views/offscreen.h"
#include "viewer_test_support.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;

namespace gaitscope::testing {
namespace {

namespace fs = std::filesystem;
using views::ViewerState;
using views::ViewerWindow;
using Box = ViewerWindow::ScreenBox;

std::string show(const Box& b) {
  std::ostringstream text;
  text << "[" << b.x0 << ", " << b.x1 << "] x [" << b.y0 << ", " << b.y1 << "]";
  return text.str();
}
bool inside(const Box& a, const Box& b) {
  return a.x0 >= b.x0 - 0.5 && a.x1 <= b.x1 + 0.5 && a.y0 >= b.y0 - 0.5 && a.y1 <= b.y1 + 0.5;
}
bool overlaps(const Box& a, const Box& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

/// A 3-key atlas whose longest step lengths are infeasible (long problem texts).
std::shared_ptr<const AtlasTable> cubeAtlas() {
  static const auto atlas = [] {
    GaitParameters base;
    base.cycles = 1;
    return std::make_shared<const AtlasTable>(computeAtlas(
        base, {"theta_max_deg=15:35:5", "step_length=0.5:0.8:4", "lean.c2=-700:-400:3"}));
  }();
  return atlas;
}

class ViewerLayout : public ::testing::TestWithParam<std::array<int, 2>> {
protected:
  void open(bool withAtlas) {
    std::string why;
    ASSERT_TRUE(views::displayAvailable(&why)) << "needs an X display (" << why << ")";
    state_ = std::make_unique<ViewerState>(GaitModel(cubeAtlas()->grid.base()));
    if (withAtlas)
      state_->attachAtlas(cubeAtlas(), kDefaultAtlasMetric);
    state_->setPlaying(false);
    views::ViewerOptions options;
    options.width = GetParam()[0];
    options.height = GetParam()[1];
    options.offscreen = true;
    window_ = std::make_unique<ViewerWindow>(*state_, options);
    window_->render();
  }
  std::unique_ptr<ViewerState> state_;
  std::unique_ptr<ViewerWindow> window_;
};

/// The RGB of every pixel in `box`.
std::vector<unsigned char> pixelsIn(vtkImageData* image, const Box& box) {
  int d[3];
  image->GetDimensions(d);
  const auto* data = static_cast<const unsigned char*>(image->GetScalarPointer());
  std::vector<unsigned char> out;
  for (int y = static_cast<int>(box.y0); y < static_cast<int>(box.y1); ++y)
    for (int x = static_cast<int>(box.x0); x < static_cast<int>(box.x1); ++x)
      for (int c = 0; c < 3; ++c)
        out.push_back(data[3 * (static_cast<std::size_t>(y) * d[0] + x) + c]);
  return out;
}

TEST_P(ViewerLayout, TheHelpIsAnOpaquePanelSizedToItsText) {
  open(false);
  const Box window{0.0, static_cast<double>(GetParam()[0]), 0.0,
                   static_cast<double>(GetParam()[1])};
  pressKey(window_->interactor(), "h");
  ASSERT_TRUE(window_->helpShown());
  const auto first = window_->capture();
  const Box panel = window_->helpPanelBox(), text = window_->helpTextBox();
  EXPECT_TRUE(inside(panel, window)) << show(panel);
  EXPECT_TRUE(inside(text, panel)) << "the text " << show(text) << " runs out of " << show(panel);
  // Sized to its text: a padding around it, no more.
  EXPECT_LE(panel.x1 - panel.x0, (text.x1 - text.x0) + 2 * std::max(8.0, 0.02 * window.y1) + 4);
  EXPECT_LE(panel.y1 - panel.y0, (text.y1 - text.y0) + 2 * std::max(8.0, 0.02 * window.y1) + 4);
  EXPECT_GE(text.y1 - text.y0, 0.3 * window.y1) << "legible: it uses the room it has";
  // Opaque: whatever the dashboard and banner show under it, the panel's pixels are the same.
  state_->setFrame(60);
  state_->setMessage("a message under the help");
  pressKey(window_->interactor(), "F1");
  const auto second = window_->capture();
  EXPECT_EQ(pixelsIn(first, panel), pixelsIn(second, panel));
  pressKey(window_->interactor(), "h");
  EXPECT_FALSE(window_->helpShown());
  EXPECT_NE(pixelsIn(window_->capture(), panel), pixelsIn(second, panel)) << "hidden again";
}

TEST_P(ViewerLayout, TheAtlasPanelAndTheInspectorKeepTheirTextInside) {
  open(true);
  const views::AtlasView& panel = *window_->atlasPanel();
  const AtlasTable& atlas = *cubeAtlas();
  std::int64_t infeasible = 0;
  while (atlas.feasible(infeasible) ||
         atlas.grid.indicesOf(infeasible)[2] != panel.slice()[0]) // a cell of the shown slice
    ++infeasible;
  sendMouse(window_->interactor(), vtkCommand::MouseMoveEvent,
            window_->displayPositionOfAtlasCell(infeasible));
  ASSERT_NE(window_->inspectorText().find("infeasible: "), std::string::npos);
  window_->capture();

  vtkRenderer* renderer = panel.renderer();
  const int* origin = renderer->GetOrigin();
  const int* size = renderer->GetSize();
  const Box viewport{static_cast<double>(origin[0]), static_cast<double>(origin[0] + size[0]),
                     static_cast<double>(origin[1]), static_cast<double>(origin[1] + size[1])};
  std::vector<Box> texts;
  for (vtkTextActor* text : panel.textActors()) {
    if (!text->GetInput() || !*text->GetInput())
      continue;
    double box[4];
    text->GetBoundingBox(renderer, box);
    const double* anchor = text->GetPositionCoordinate()->GetComputedDoubleViewportValue(renderer);
    texts.push_back({origin[0] + anchor[0] + box[0], origin[0] + anchor[0] + box[1] + 1,
                     origin[1] + anchor[1] + box[2], origin[1] + anchor[1] + box[3] + 1});
    EXPECT_TRUE(inside(texts.back(), viewport))
        << "'" << text->GetInput() << "' " << show(texts.back()) << " leaves " << show(viewport);
  }
  for (std::size_t i = 0; i < texts.size(); ++i)
    for (std::size_t j = i + 1; j < texts.size(); ++j)
      EXPECT_FALSE(overlaps(texts[i], texts[j])) << show(texts[i]) << " / " << show(texts[j]);
  const Box inspector = window_->inspectorTextBox(), area = window_->inspectorArea();
  EXPECT_TRUE(inside(inspector, area))
      << "the inspector " << show(inspector) << " runs out of " << show(area) << ":\n"
      << window_->inspectorText();
}

INSTANTIATE_TEST_SUITE_P(Viewer, ViewerLayout,
                         ::testing::Values(std::array{800, 600}, std::array{1280, 720},
                                           std::array{1600, 900}, std::array{3840, 2160}),
                         [](const ::testing::TestParamInfo<std::array<int, 2>>& info) {
                           return std::to_string(info.param[0]) + "x" +
                                  std::to_string(info.param[1]);
                         });

// 's' writes the screenshot and says so on standard error, as every output is reported; a
// screenshot that cannot be written says why there too.
TEST(ViewerScreenshot, IsReportedOnStandardError) {
  std::string why;
  ASSERT_TRUE(views::displayAvailable(&why)) << "needs an X display (" << why << ")";
  const fs::path folder = fs::path(GAITSCOPE_BINARY_DIR) / "viewer_test_output" / "screenshot";
  fs::remove_all(folder);
  fs::create_directories(folder);
  ViewerState state{GaitModel(GaitParameters{})};
  state.setPlaying(false);
  state.setFrame(42);
  views::ViewerOptions options;
  options.width = 640;
  options.height = 480;
  options.offscreen = true;
  options.screenshotFolder = folder;
  ViewerWindow window(state, options);
  window.render();
  ::testing::internal::CaptureStderr();
  pressKey(window.interactor(), "s");
  const std::string written = ::testing::internal::GetCapturedStderr();
  const fs::path shot = fs::absolute(folder / "gaitscope-42.png");
  EXPECT_TRUE(fs::exists(shot));
  EXPECT_EQ(written, "gaitscope: wrote " + shot.string() + " (screenshot of frame 42)\n");

  fs::remove_all(folder); // the folder is gone: the write fails
  ::testing::internal::CaptureStderr();
  pressKey(window.interactor(), "s");
  const std::string failed = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(failed.rfind("gaitscope: screenshot failed: ", 0), 0u) << failed;
  EXPECT_TRUE(state.messageIsError());
}

} // namespace
} // namespace gaitscope::testing
