// The viewer window on an endless walk (gaitscope view's default), offscreen under Xvfb:
// playback goes past the configured frames and past the window of kept frames, and every
// view, the header and the time slider follow the frames on display; the foot velocity
// ellipses are never stale (playback, scrubbing, a parameter edit).
#include <cmath>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include <vtkCommand.h>
#include <vtkRenderWindowInteractor.h>

#include "gaitscope/solver/walk.h"
#include "gaitscope_viewer/viewer_window.h"
#include "gaitscope_views/dashboard.h"
#include "gaitscope_views/offscreen.h"
#include "gaitscope_views/skeleton_view.h"
#include "gaitscope_views/velocity_ellipse.h"
#include "gaitscope_views/workspace_view.h"
#include "viewer_test_support.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;

namespace gaitscope::testing {
namespace {

using views::ViewerState;
using views::ViewerWindow;

class EndlessWindow : public ::testing::Test {
protected:
  void SetUp() override {
    std::string why;
    ASSERT_TRUE(views::displayAvailable(&why))
        << "needs an X display (" << why << "); run under xvfb-run";
    state_ = std::make_unique<ViewerState>(model_, views::WalkLength::Endless);
    views::ViewerOptions options;
    options.width = 640;
    options.height = 480;
    options.offscreen = true;
    window_ = std::make_unique<ViewerWindow>(*state_, options);
    window_->render();
  }
  void click(std::array<int, 2> at) { clickAt(window_->interactor(), at); }
  /// The skeleton's ellipses have the current frame's σ (lengths at the drawing scale).
  void expectEllipsesOfTheCurrentFrame() {
    const FrameData& frame = state_->currentFrame();
    for (Side side : {Side::Right, Side::Left}) {
      const LegFrame& leg = frame.leg(side);
      for (const views::DrawnEllipse& drawn :
           {window_->dashboard().skeleton().velocityEllipse(side),
            window_->dashboard().workspace().velocityEllipse(side)}) {
        EXPECT_NEAR(glm::length(drawn.major), views::kEllipseMetresPerMetrePerSecond * leg.sigmaMax,
                    1e-12)
            << "frame " << frame.frame;
        EXPECT_NEAR(glm::length(drawn.minor), views::kEllipseMetresPerMetrePerSecond * leg.sigmaMin,
                    1e-12)
            << "frame " << frame.frame;
      }
    }
  }

  GaitModel model_{GaitParameters{}};
  std::unique_ptr<ViewerState> state_;
  std::unique_ptr<ViewerWindow> window_;
};

TEST_F(EndlessWindow, PlaysPastTheConfiguredWalkAndTheWindowOfKeptFrames) {
  ASSERT_TRUE(state_->playing());
  // 15 s at 1×: 1500 frames, past the configured 325 and past the 1081 kept.
  for (int i = 0; i < 150; ++i)
    window_->tick(0.1);
  EXPECT_TRUE(state_->playing());
  EXPECT_EQ(state_->currentFrame().frame, 1500);
  EXPECT_GT(state_->currentFrame().frame, expectedFrameCount(model_));
  EXPECT_GT(state_->firstFrameNumber(), 0);
  EXPECT_EQ(window_->dashboard().frame(), state_->frame());
  const std::string header = window_->dashboard().headerText();
  EXPECT_NE(header.find("frame 1500 / " + std::to_string(state_->frames().back().frame)),
            std::string::npos)
      << header;
  expectEllipsesOfTheCurrentFrame();
  // The slider covers the window: its left end is the oldest kept frame.
  click(window_->timeSliderPosition(0.0));
  EXPECT_EQ(state_->currentFrame().frame, state_->firstFrameNumber());
  EXPECT_FALSE(state_->playing());
  expectEllipsesOfTheCurrentFrame();
  click(window_->timeSliderPosition(1.0));
  EXPECT_EQ(state_->currentFrame().frame, state_->frames().back().frame);
  expectEllipsesOfTheCurrentFrame();
}

TEST_F(EndlessWindow, AParameterEditRedrawsTheEllipsesOfTheNewWalk) {
  for (int i = 0; i < 8; ++i)
    window_->tick(0.1);
  const FrameData before = state_->currentFrame();
  ASSERT_TRUE(state_->setParameter(views::ViewerParameter::StepLength, 0.5));
  window_->render();
  ASSERT_NE(state_->currentFrame().leg(Side::Left).sigmaMin, before.leg(Side::Left).sigmaMin);
  expectEllipsesOfTheCurrentFrame();
  EXPECT_TRUE(state_->endless());
}

} // namespace
} // namespace gaitscope::testing
