// The real viewer window, offscreen under Xvfb: key presses and mouse events go through the
// interactor (InvokeEvent and vtkInteractorEventRecorder, never Start()), and the tests check
// the state and the rendered pixels. Run under xvfb-run -a -s "-screen 0 1280x1024x24".
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include <vtkCommand.h>
#include <vtkImageData.h>
#include <vtkInteractorEventRecorder.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkRenderWindowInteractor.h>

#include "gaitscope/solver/kinematics.h"
#include "gaitscope/solver/walk.h"
#include "gaitscope_viewer/viewer_window.h"
#include "gaitscope_views/dashboard.h"
#include "gaitscope_views/detj_field_view.h"
#include "gaitscope_views/gait_chart.h"
#include "gaitscope_views/offscreen.h"
#include "gaitscope_views/skeleton_view.h"
#include "gaitscope_views/workspace_view.h"
#include "image_compare.h"
#include "viewer_test_support.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;

namespace gaitscope::testing {
namespace {

namespace fs = std::filesystem;
using views::DisplayMode;
using views::ViewerParameter;
using views::ViewerSelection;
using views::ViewerState;
using views::ViewerWindow;

constexpr int kWidth = 800, kHeight = 600; // small: fast under llvmpipe, still legible
constexpr double kDegPerRad = 180.0 / std::numbers::pi;

/// Pixels (RGB) that differ between two images of the same size.
int differingPixels(vtkImageData* a, vtkImageData* b) {
  int da[3], db[3];
  a->GetDimensions(da);
  b->GetDimensions(db);
  if (da[0] != db[0] || da[1] != db[1])
    return -1;
  const auto* pa = static_cast<const unsigned char*>(a->GetScalarPointer());
  const auto* pb = static_cast<const unsigned char*>(b->GetScalarPointer());
  int count = 0;
  for (int i = 0; i < da[0] * da[1]; ++i)
    if (pa[3 * i] != pb[3 * i] || pa[3 * i + 1] != pb[3 * i + 1] || pa[3 * i + 2] != pb[3 * i + 2])
      ++count;
  return count;
}

class ViewerWindowTest : public ::testing::Test {
protected:
  void SetUp() override {
    std::string why;
    ASSERT_TRUE(views::displayAvailable(&why))
        << "the viewer tests need an X display (" << why
        << "); run under xvfb-run -a -s \"-screen 0 1280x1024x24\"";
    folder_ = fs::path(GAITSCOPE_BINARY_DIR) / "viewer_test_output" /
              ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(folder_);
    fs::create_directories(folder_);
    state_ = std::make_unique<ViewerState>(model_);
    state_->setPlaying(false);
    views::ViewerOptions options;
    options.width = kWidth;
    options.height = kHeight;
    options.offscreen = true;
    options.screenshotFolder = folder_;
    window_ = std::make_unique<ViewerWindow>(*state_, options);
    window_->render();
  }

  void key(const char* symbol) { pressKey(window_->interactor(), symbol); }
  void mouse(unsigned long event, std::array<int, 2> at) {
    sendMouse(window_->interactor(), event, at);
  }
  void click(std::array<int, 2> at) { clickAt(window_->interactor(), at); }
  /// The views only: the message banner is cleared so images compare what the views draw.
  vtkSmartPointer<vtkImageData> viewsImage() {
    state_->setMessage("");
    return window_->capture();
  }

  GaitModel model_{GaitParameters{}};
  std::unique_ptr<ViewerState> state_;
  std::unique_ptr<ViewerWindow> window_;
  fs::path folder_;
};

TEST_F(ViewerWindowTest, F1ChangesTheImageAndF1AgainRestoresIt) {
  state_->setFrame(60);
  const auto full = viewsImage();
  key("F1");
  EXPECT_EQ(state_->displayMode(), DisplayMode::Stick);
  EXPECT_NE(window_->bannerText().find("stick"), std::string::npos);
  const auto stick = viewsImage();
  EXPECT_GT(differingPixels(full, stick), 500) << "the stick figure should look different";
  key("F1");
  EXPECT_EQ(state_->displayMode(), DisplayMode::Full);
  EXPECT_EQ(differingPixels(full, viewsImage()), 0);
  key("F2");
  EXPECT_EQ(window_->dashboard().skeleton().jointGlyphCount(), 7);
  EXPECT_GT(differingPixels(full, viewsImage()), 500);
}

TEST_F(ViewerWindowTest, EventRecorderStringDrivesTheSameKeys) {
  vtkNew<vtkInteractorEventRecorder> recorder;
  recorder->SetInteractor(window_->interactor());
  recorder->ReadFromInputStringOn();
  recorder->SetInputString("# StreamVersion 1.1\n"
                           "KeyPressEvent 10 10 0 0 1 F2\n"
                           "KeyReleaseEvent 10 10 0 0 1 F2\n"
                           "KeyPressEvent 10 10 0 0 1 period\n"
                           "KeyPressEvent 10 10 0 0 1 period\n"
                           "KeyPressEvent 10 10 0 0 1 plus\n");
  recorder->On();
  recorder->Play();
  recorder->Off();
  EXPECT_EQ(state_->displayMode(), DisplayMode::Legs);
  EXPECT_EQ(state_->frame(), 2);
  EXPECT_NEAR(state_->singularThreshold(), 0.11, 1e-12);
}

TEST_F(ViewerWindowTest, ThresholdKeysMoveTheBandAndComeBack) {
  state_->setFrame(60);
  const auto before = viewsImage();
  for (int i = 0; i < 10; ++i)
    key(i % 2 ? "plus" : "KP_Add");
  EXPECT_NEAR(state_->singularThreshold(), 0.20, 1e-12);
  // The det J field's band edge now lies where |sin ζ| = 0.2.
  for (double zeta : window_->dashboard().detJField().bandContourZetaDeg())
    EXPECT_NEAR(std::abs(std::sin(zeta / kDegPerRad)), 0.20, 0.01) << zeta;
  EXPECT_NE(window_->bannerText().find("|sin \xce\xb6| < 0.20"), std::string::npos)
      << window_->bannerText();
  const auto wide = viewsImage();
  EXPECT_GT(differingPixels(before, wide), 500);
  for (int i = 0; i < 10; ++i)
    key("minus");
  EXPECT_EQ(differingPixels(before, viewsImage()), 0);
}

TEST_F(ViewerWindowTest, OppositeArrowTurnsTheFigureWithoutMovingTheCamera) {
  const int n = model_.parameters().stepsPerState;
  state_->setFrame(2 * n + 5);
  window_->render();
  key("Left");
  ASSERT_TRUE(state_->reversalPending());
  EXPECT_NE(window_->statusText().find("turning"), std::string::npos);
  // The slider now spans the longer timeline.
  const int last = state_->frameCount() - 1;
  ASSERT_GT(last, expectedFrameCount(model_) - 1);
  // Through the turn (State 0 while the heading swings) the skeleton camera stands still.
  std::optional<double> cameraX;
  int turnFrames = 0;
  const auto frames = state_->frames();
  vtkSmartPointer<vtkImageData> turnStart;
  for (int i = 2 * n + 5; i < last; ++i) {
    const FrameData& f = frames[i];
    if (f.state != 0 || f.heading <= 0.0 || f.heading >= std::numbers::pi)
      continue;
    state_->setFrame(i);
    window_->render();
    if (!cameraX)
      cameraX = window_->skeletonCameraX();
    EXPECT_DOUBLE_EQ(window_->skeletonCameraX(), *cameraX) << "frame " << i;
    ++turnFrames;
  }
  EXPECT_GE(turnFrames, model_.parameters().turnFrames - 1);
  // After the turn the figure walks toward −x.
  key("End");
  EXPECT_EQ(state_->direction(), -1);
  EXPECT_LT(state_->currentFrame().joint(Joint::Pelvis).x, *cameraX);
}

TEST_F(ViewerWindowTest, TimeSliderScrubsTheWholeRun) {
  const int last = state_->frameCount() - 1;
  const auto start = viewsImage();
  click(window_->timeSliderPosition(0.5));
  EXPECT_NEAR(state_->frame(), last / 2, 2);
  EXPECT_FALSE(state_->playing());
  EXPECT_EQ(window_->dashboard().frame(), state_->frame()); // every view follows
  EXPECT_GT(differingPixels(start, viewsImage()), 500);
  click(window_->timeSliderPosition(1.0));
  EXPECT_EQ(state_->frame(), last);
  click(window_->timeSliderPosition(0.0));
  EXPECT_EQ(state_->frame(), 0);
}

TEST_F(ViewerWindowTest, HoverOnAJointShowsThatLegsReadout) {
  const auto frame = state_->frames();
  // Early State 1: the right leg lifts, so its knee is clear of the left one on screen.
  state_->setFrame(8);
  window_->render();
  mouse(vtkCommand::MouseMoveEvent, window_->displayPositionOf(Joint::KneeR));
  ASSERT_EQ(state_->selection().kind, ViewerSelection::Kind::Joint);
  EXPECT_EQ(state_->selection().joint, Joint::KneeR);
  EXPECT_NE(window_->inspectorText().find("knee_r (right leg)"), std::string::npos)
      << window_->inspectorText();
  // Nothing under the cursor keeps the last selection.
  mouse(vtkCommand::MouseMoveEvent, {2, kHeight - 2});
  EXPECT_EQ(state_->selection().joint, Joint::KneeR);
  (void)frame;
}

TEST_F(ViewerWindowTest, HoverOnTheFieldsShowsTheirValues) {
  const double u = model_.upperLeg(), lower = model_.lowerLeg();
  mouse(vtkCommand::MouseMoveEvent, window_->displayPositionOfDetJ(20.0, 30.0));
  ASSERT_EQ(state_->selection().kind, ViewerSelection::Kind::DetJField);
  const ViewerSelection s = state_->selection();
  EXPECT_NEAR(s.thetaDeg, 20.0, 1.0);
  EXPECT_NEAR(s.zetaDeg, 30.0, 1.0);
  // The field image (the views' own sampling) agrees with u·L·sin ζ at the picked point.
  EXPECT_NEAR(window_->dashboard().detJField().fieldValueAt(s.thetaDeg, s.zetaDeg),
              jacobianDeterminant({u, lower}, s.zetaDeg / kDegPerRad), 0.003);
  EXPECT_NE(window_->inspectorText().find("det J field"), std::string::npos);

  mouse(vtkCommand::MouseMoveEvent, window_->displayPositionOfWorkspace(0.1, -0.7));
  ASSERT_EQ(state_->selection().kind, ViewerSelection::Kind::Workspace);
  const ViewerSelection w = state_->selection();
  EXPECT_NEAR(w.forward, 0.1, 0.02);
  EXPECT_NEAR(w.up, -0.7, 0.02);
  const double r = std::hypot(w.forward, w.up);
  const double cosZeta = (r * r - u * u - lower * lower) / (2 * u * lower);
  EXPECT_NEAR(window_->dashboard().workspace().fieldValueAt(w.forward, w.up),
              u * lower * std::sqrt(1 - cosZeta * cosZeta), 0.01);
}

TEST_F(ViewerWindowTest, ChartClickMovesEveryViewToThatPercent) {
  state_->setFrame(150); // cycle 2
  window_->render();
  const views::GaitChart* chart = window_->dashboard().chart();
  ASSERT_NE(chart, nullptr);
  const int cycle = chart->displayedCycle();
  ASSERT_EQ(cycle, state_->currentFrame().cycle);
  click(window_->displayPositionOfChartPercent(40.0));
  EXPECT_EQ(state_->currentFrame().cycle, cycle);
  EXPECT_NEAR(state_->currentFrame().cyclePercent, 40.0, 1.5);
  EXPECT_EQ(window_->dashboard().frame(), state_->frame());
  ASSERT_TRUE(chart->cursorPercent().has_value());
  EXPECT_NEAR(*chart->cursorPercent(), state_->currentFrame().cyclePercent, 1e-9);
}

TEST_F(ViewerWindowTest, ParameterSliderRecomputesOrShowsTheValidationMessage) {
  const auto revision = state_->walkRevision();
  // Step length slider 0.2..1.2 m: its right end asks for 1.2 m, beyond the legs' reach.
  click(window_->parameterSliderPosition(ViewerParameter::StepLength, 1.0));
  EXPECT_EQ(state_->walkRevision(), revision);
  EXPECT_TRUE(state_->messageIsError());
  EXPECT_NE(window_->bannerText().find("step_length = 1.2 rejected"), std::string::npos)
      << window_->bannerText();
  EXPECT_DOUBLE_EQ(state_->parameter(ViewerParameter::StepLength), 0.65);

  click(window_->parameterSliderPosition(ViewerParameter::StepLength,
                                         0.3)); // ≈ 0.5 m (the knob sits at 0.45)
  const double stepLength = state_->parameter(ViewerParameter::StepLength);
  EXPECT_NEAR(stepLength, 0.5, 0.02) << window_->bannerText();
  EXPECT_GT(state_->walkRevision(), revision);
  GaitParameters changed = model_.parameters();
  changed.stepLength = stepLength;
  EXPECT_EQ(state_->frameCount(), static_cast<int>(simulateWalk(GaitModel(changed)).size()));
  EXPECT_DOUBLE_EQ(state_->frames()[120].joint(Joint::Pelvis).x,
                   simulateWalk(GaitModel(changed))[120].joint(Joint::Pelvis).x);
}

TEST_F(ViewerWindowTest, HelpScreenshotZoomAndQuit) {
  const auto plain = viewsImage();
  key("h");
  EXPECT_TRUE(window_->helpShown());
  EXPECT_GT(differingPixels(plain, viewsImage()), 2000);
  key("h");
  EXPECT_FALSE(window_->helpShown());

  state_->setFrame(42);
  key("s");
  const fs::path shot = folder_ / "gaitscope-42.png";
  ASSERT_TRUE(fs::exists(shot)) << window_->bannerText();
  EXPECT_NE(window_->bannerText().find(fs::absolute(shot).string()), std::string::npos);
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(shot.string().c_str());
  reader->Update();
  int size[3];
  reader->GetOutput()->GetDimensions(size);
  EXPECT_EQ(size[0], kWidth);
  EXPECT_EQ(size[1], kHeight);
  for (const auto& entry : fs::directory_iterator(folder_))
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos);

  const double zoom = window_->skeletonZoom();
  const auto skeleton = window_->displayPositionOf(Joint::Pelvis);
  mouse(vtkCommand::MouseWheelForwardEvent, skeleton);
  EXPECT_LT(window_->skeletonZoom(), zoom);
  key("r");
  EXPECT_DOUBLE_EQ(window_->skeletonZoom(), zoom);

  key("q");
  EXPECT_TRUE(state_->quitRequested());
}

TEST_F(ViewerWindowTest, MatchesBaseline) {
  state_->setFrame(60);
  state_->selectJoint(Joint::KneeR);
  const auto image = viewsImage();
  EXPECT_TRUE(matchesBaseline(image, "ViewerWindow"));
}

} // namespace
} // namespace gaitscope::testing
