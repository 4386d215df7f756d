// The viewer's normative chart ('n'): the state toggles it with a message and the help lists
// it; in the window the dashboard's chart becomes the NormativeChart of the walk on display
// (only the chart's viewport changes), follows a recomputed walk, ignores chart clicks, and
// 'n' again restores the exact picture. The window tests need an X display (xvfb-run).
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include <vtkCommand.h>
#include <vtkImageData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include "gaitscope/analysis/metrics.h"
#include "gaitscope/io/data_paths.h"
#include "gaitscope/solver/walk.h"
#include "gaitscope_viewer/viewer_window.h"
#include "gaitscope_views/dashboard.h"
#include "gaitscope_views/normative_chart.h"
#include "gaitscope_views/offscreen.h"
#include "gaitscope_views/skeleton_view.h"
#include "viewer_test_support.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;
using namespace gaitscope::io;

namespace gaitscope::testing {
namespace {

using views::ViewerParameter;
using views::ViewerState;
using views::ViewerWindow;

/// Pixels that differ, and how many of them lie outside `renderer`'s viewport.
std::pair<int, int> differences(vtkImageData* a, vtkImageData* b, vtkRenderer* renderer) {
  int size[3];
  a->GetDimensions(size);
  const double* viewport = renderer->GetViewport();
  const auto* pa = static_cast<const unsigned char*>(a->GetScalarPointer());
  const auto* pb = static_cast<const unsigned char*>(b->GetScalarPointer());
  int all = 0, outside = 0;
  for (int y = 0; y < size[1]; ++y)
    for (int x = 0; x < size[0]; ++x) {
      const int i = 3 * (y * size[0] + x);
      if (pa[i] == pb[i] && pa[i + 1] == pb[i + 1] && pa[i + 2] == pb[i + 2])
        continue;
      ++all;
      const double u = (x + 0.5) / size[0], v = (y + 0.5) / size[1];
      if (u < viewport[0] || u > viewport[2] || v < viewport[1] || v > viewport[3])
        ++outside;
    }
  return {all, outside};
}

TEST(ViewerNormative, NKeyTogglesTheNormativeChartAndTheHelpListsIt) {
  ViewerState state{GaitModel(GaitParameters{})};
  EXPECT_FALSE(state.normativeChart());
  EXPECT_EQ(state.handleKey("n"), views::KeyResult::Handled);
  EXPECT_TRUE(state.normativeChart());
  EXPECT_NE(state.message().find("normative"), std::string::npos) << state.message();
  state.handleKey("N");
  EXPECT_FALSE(state.normativeChart());
  EXPECT_NE(state.message().find("gait cycle"), std::string::npos) << state.message();
  EXPECT_NE(views::viewerHelpText().find("  n  "), std::string::npos);
}

class ViewerNormativeWindow : public ::testing::Test {
protected:
  void SetUp() override {
    std::string why;
    ASSERT_TRUE(views::displayAvailable(&why))
        << "the viewer tests need an X display (" << why
        << "); run under xvfb-run -a -s \"-screen 0 1280x1024x24\"";
    state_ = std::make_unique<ViewerState>(GaitModel(GaitParameters{}));
    state_->setPlaying(false);
    views::ViewerOptions options;
    options.width = 800;
    options.height = 600;
    options.offscreen = true;
    window_ = std::make_unique<ViewerWindow>(*state_, options);
    window_->render();
  }
  void key(const char* symbol) { pressKey(window_->interactor(), symbol); }
  vtkSmartPointer<vtkImageData> viewsImage() {
    state_->setMessage("");
    return window_->capture();
  }

  std::unique_ptr<ViewerState> state_;
  std::unique_ptr<ViewerWindow> window_;
};

TEST_F(ViewerNormativeWindow, TheChartsPlaceShowsTheWalksNormativeChart) {
  state_->setFrame(150);
  const auto before = viewsImage();
  EXPECT_EQ(window_->dashboard().normativeChart(), nullptr);
  key("n");
  views::NormativeChart* chart = window_->dashboard().normativeChart();
  ASSERT_NE(chart, nullptr);
  const GaitModel& model = state_->model();
  const auto frames = state_->frames();
  const RealismReport expected =
      computeRealism(loadDefaultNormativeReference(), frames, computeMetrics(model, frames).speed,
                     model.legLength());
  EXPECT_EQ(chart->report().scores.gpsDeg, expected.scores.gpsDeg);
  EXPECT_EQ(chart->frame(), 150);
  ASSERT_TRUE(chart->cursorPercent());
  const auto normative = viewsImage();
  const auto [changed, outside] = differences(before, normative, chart->renderer());
  EXPECT_GT(changed, 2000);
  EXPECT_EQ(outside, 0) << "only the chart's viewport changes";

  // A click on it is not a move in time.
  const double* viewport = chart->renderer()->GetViewport();
  const int* size = window_->window()->GetSize();
  const int x = static_cast<int>(0.5 * (viewport[0] + viewport[2]) * size[0]);
  const int y = static_cast<int>(0.5 * (viewport[1] + viewport[3]) * size[1]);
  vtkRenderWindowInteractor* iren = window_->interactor();
  iren->SetEventInformation(x, y, 0, 0);
  iren->InvokeEvent(vtkCommand::LeftButtonPressEvent, nullptr);
  iren->InvokeEvent(vtkCommand::LeftButtonReleaseEvent, nullptr);
  EXPECT_EQ(state_->frame(), 150);
  EXPECT_THROW(window_->displayPositionOfChartPercent(40.0), std::logic_error);

  key("n");
  EXPECT_EQ(window_->dashboard().normativeChart(), nullptr);
  const auto again = viewsImage();
  EXPECT_EQ(differences(before, again, window_->dashboard().skeleton().renderer()).first, 0)
      << "the gait chart comes back exactly";
}

TEST_F(ViewerNormativeWindow, ARecomputedWalkGetsItsOwnAnalysis) {
  key("n");
  const double before = window_->dashboard().normativeChart()->report().scores.gpsDeg;
  ASSERT_TRUE(state_->setParameter(ViewerParameter::ThetaMax, 25.0));
  window_->render();
  ASSERT_NE(window_->dashboard().normativeChart(), nullptr) << "still in normative mode";
  const double after = window_->dashboard().normativeChart()->report().scores.gpsDeg;
  EXPECT_NE(after, before);
  GaitParameters parameters;
  parameters.thetaMaxDeg = 25.0;
  const GaitModel model(parameters);
  const auto frames = simulateWalk(model);
  EXPECT_EQ(after, computeRealism(loadDefaultNormativeReference(), frames,
                                  computeMetrics(model, frames).speed, model.legLength())
                       .scores.gpsDeg);
}

} // namespace
} // namespace gaitscope::testing
