// The foot velocity ellipses of the skeleton view and the workspace map against the core
// (σ and left singular vectors of each leg's J at the frame on display), never stale:
// after jumps back and forth, a threshold change and a new walk (setFrames); the "1 m/s"
// scale bar at the ellipses' scale; and the workspace map's band edges visible over its
// rings at every threshold (pixels, needs an X display).
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include "gaitscope/solver/kinematics.h"
#include "gaitscope_views/frame_choice.h"
#include "gaitscope_views/offscreen.h"
#include "gaitscope_views/skeleton_view.h"
#include "gaitscope_views/velocity_ellipse.h"
#include "gaitscope_views/workspace_view.h"
#include "image_compare.h"
#include "views_test_support.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;

namespace gaitscope::testing {
namespace {

constexpr std::array<Side, 2> kSides{Side::Right, Side::Left};
constexpr double kScale = views::kEllipseMetresPerMetrePerSecond;

Joint footOf(Side side) {
  return side == Side::Right ? Joint::FootR : Joint::FootL;
}
Joint hipOf(Side side) {
  return side == Side::Right ? Joint::HipR : Joint::HipL;
}

void expectNear(const glm::dvec3& a, const glm::dvec3& b, double tolerance, const char* what) {
  EXPECT_NEAR(glm::length(a - b), 0.0, tolerance) << what;
}

/// Semi-axes agree up to their sign (an ellipse is symmetric).
void expectAxis(const glm::dvec3& drawn, const glm::dvec3& expected, const char* what) {
  EXPECT_NEAR(std::min(glm::length(drawn - expected), glm::length(drawn + expected)), 0.0, 1e-9)
      << what;
}

/// What the skeleton must draw at `frame`: σ·scale along J's left singular vectors, in the
/// walker's sagittal plane (forward by the heading, up), centred on the foot.
views::DrawnEllipse expectedInWorld(const GaitModel& model, const FrameData& frame, Side side) {
  const LegFrame& leg = frame.leg(side);
  const FootVelocityEllipse svd =
      footVelocityEllipse({model.upperLeg(), model.lowerLeg()}, {leg.hipAngle, leg.kneeFlexion});
  const glm::dvec3 forward{std::cos(frame.heading), 0.0, -std::sin(frame.heading)};
  const glm::dvec3 up{0.0, 1.0, 0.0};
  views::DrawnEllipse e;
  e.centre = frame.joint(footOf(side));
  e.major = kScale * leg.sigmaMax * (svd.majorAxis.x * forward + svd.majorAxis.y * up);
  e.minor = kScale * leg.sigmaMin * (svd.minorAxis.x * forward + svd.minorAxis.y * up);
  return e;
}

/// The same in the workspace map's plane: (forward, up) from the leg's hip.
views::DrawnEllipse expectedInMap(const GaitModel& model, const FrameData& frame, Side side) {
  const views::DrawnEllipse world = expectedInWorld(model, frame, side);
  const glm::dvec3 forward{std::cos(frame.heading), 0.0, -std::sin(frame.heading)};
  auto toMap = [&](const glm::dvec3& v) { return glm::dvec3(glm::dot(v, forward), v.y, 0.0); };
  views::DrawnEllipse e;
  e.centre = toMap(frame.joint(footOf(side)) - frame.joint(hipOf(side)));
  e.major = toMap(world.major);
  e.minor = toMap(world.minor);
  return e;
}

void expectWorkspaceEllipses(const views::WorkspaceView& view, const GaitModel& model,
                             const FrameData& frame) {
  for (Side side : kSides) {
    SCOPED_TRACE(::testing::Message() << "frame " << frame.frame << " side " << int(side));
    const views::DrawnEllipse drawn = view.velocityEllipse(side);
    const views::DrawnEllipse expected = expectedInMap(model, frame, side);
    expectNear(drawn.centre, expected.centre, 1e-12, "centre on the foot");
    expectAxis(drawn.major, expected.major, "major semi-axis");
    expectAxis(drawn.minor, expected.minor, "minor semi-axis");
  }
}

void expectSkeletonEllipses(const views::SkeletonView& view, const GaitModel& model,
                            const FrameData& frame) {
  for (Side side : kSides) {
    SCOPED_TRACE(::testing::Message() << "frame " << frame.frame << " side " << int(side));
    const views::DrawnEllipse drawn = view.velocityEllipse(side);
    const views::DrawnEllipse expected = expectedInWorld(model, frame, side);
    expectNear(drawn.centre, expected.centre, 1e-12, "centre on the foot");
    expectAxis(drawn.major, expected.major, "major semi-axis");
    expectAxis(drawn.minor, expected.minor, "minor semi-axis");
    // σmin·σmax = |det J|: the drawn area is π·scale²·|det J|.
    EXPECT_NEAR(glm::length(drawn.major) * glm::length(drawn.minor),
                kScale * kScale * std::abs(frame.leg(side).detJ), 1e-12);
  }
}

TEST(VelocityEllipse, SkeletonDrawsEachFootsEllipseOfTheFrameOnDisplay) {
  const auto& walk = defaultWalk();
  views::SkeletonView view(walk.frames, walk.model);
  // Jumps forward and back (scrubbing), including the rest, a straight and a bent knee.
  for (int index : {0, 200, 59, 60, 300, 12, 59}) {
    view.setFrame(index);
    expectSkeletonEllipses(view, walk.model, walk.frames[static_cast<std::size_t>(index)]);
  }
  // A straight stance knee: the ellipse is a segment (σmin = 0) perpendicular to the leg.
  const int straight = *views::frameAtCyclePercent(walk.frames, 55.0);
  view.setFrame(straight);
  ASSERT_LT(walk.frames[straight].leg(Side::Right).absSinKnee, 0.05);
  EXPECT_LT(glm::length(view.velocityEllipse(Side::Right).minor),
            0.1 * glm::length(view.velocityEllipse(Side::Right).major));
}

TEST(VelocityEllipse, ColourFollowsTheKneesSinAndTheLiveThreshold) {
  const auto& walk = defaultWalk();
  views::SkeletonView view(walk.frames, walk.model);
  // A knee just inside the band (|sin ζ| > 0), the other leg bent.
  const auto entries = views::singularBandEntries(walk.frames, walk.model.singularThreshold());
  ASSERT_FALSE(entries.empty());
  const views::BandEntry entry = entries.front();
  const Side other = entry.side == Side::Right ? Side::Left : Side::Right;
  const double absSin = walk.frames[entry.frame].leg(entry.side).absSinKnee;
  ASSERT_GT(absSin, 0.01);
  ASSERT_GT(walk.frames[entry.frame].leg(other).absSinKnee, walk.model.singularThreshold());
  view.setFrame(entry.frame);
  EXPECT_GT(view.velocityEllipse(entry.side).colour[0], 0.9); // the band's warm end
  EXPECT_LT(view.velocityEllipse(other).colour[0], 0.6);      // outside the band: cool
  // Below the knee's |sin ζ| the same knee is outside the band: its ellipse turns cool.
  view.setSingularThreshold(0.5 * absSin);
  EXPECT_LT(view.velocityEllipse(entry.side).colour[0], 0.6);
}

TEST(VelocityEllipse, WorkspaceDrawsTheSameEllipseRelativeToTheHip) {
  const auto& walk = defaultWalk();
  views::WorkspaceView view(walk.frames, walk.model);
  for (int index : {40, 59, 250, 3}) {
    view.setFrame(index);
    expectWorkspaceEllipses(view, walk.model, walk.frames[static_cast<std::size_t>(index)]);
  }
}

TEST(VelocityEllipse, ANewWalkReplacesTheEllipsesAtOnce) {
  const auto& walk = defaultWalk();
  views::SkeletonView skeleton(walk.frames, walk.model);
  views::WorkspaceView workspace(walk.frames, walk.model);
  skeleton.setFrame(80);
  workspace.setFrame(80);
  // The viewer's walk after a turn or a longer step: the same index, other frames.
  GaitParameters parameters;
  parameters.stepLength = 0.5;
  const GaitModel model(parameters);
  ASSERT_EQ(model.upperLeg(), walk.model.upperLeg());
  const auto other = simulateWalk(model);
  ASSERT_NE(other[80].leg(Side::Left).kneeFlexion, walk.frames[80].leg(Side::Left).kneeFlexion);
  skeleton.setFrames(other);
  workspace.setFrames(other);
  expectSkeletonEllipses(skeleton, model, other[80]);
  expectWorkspaceEllipses(workspace, model, other[80]);
}

TEST(VelocityEllipse, ScaleBarIsOneMetrePerSecondAtTheEllipsesScale) {
  ASSERT_TRUE(gaitscope::testing::displayAvailableForTests());
  const auto& walk = defaultWalk();
  views::OffscreenScene scene(views::ViewKind::Skeleton, walk.frames, walk.model, 400, 300);
  scene.capture();
  vtkRenderer* renderer = scene.find<views::SkeletonView>()->renderer();
  const double metresPerPixel = 2.0 * renderer->GetActiveCamera()->GetParallelScale() / 300.0;
  EXPECT_NEAR(scene.find<views::SkeletonView>()->scaleBarPixels(), kScale / metresPerPixel, 1e-9);
  // Zoomed (the viewer's wheel): the bar follows on the next render.
  renderer->GetActiveCamera()->SetParallelScale(0.5 *
                                                renderer->GetActiveCamera()->GetParallelScale());
  scene.capture();
  EXPECT_NEAR(scene.find<views::SkeletonView>()->scaleBarPixels(), 2.0 * kScale / metresPerPixel,
              1e-9);
}

/// The pixel of `image` at world point (x, y) of `renderer`.
std::array<double, 3> pixelAt(vtkImageData* image, vtkRenderer* renderer, double x, double y) {
  renderer->SetWorldPoint(x, y, 0.0, 1.0);
  renderer->WorldToDisplay();
  const double* d = renderer->GetDisplayPoint();
  const int px = static_cast<int>(std::lround(d[0])), py = static_cast<int>(std::lround(d[1]));
  std::array<double, 3> rgb{};
  for (int c = 0; c < 3; ++c)
    rgb[static_cast<std::size_t>(c)] = image->GetScalarComponentAsDouble(px, py, 0, c) / 255.0;
  return rgb;
}

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

TEST(WorkspaceBand, EdgesAreSeenOverTheRingsAtEveryThreshold) {
  ASSERT_TRUE(gaitscope::testing::displayAvailableForTests());
  const auto& walk = defaultWalk();
  const std::array<double, 3> orange{1.0, 0.55, 0.0}, red{0.75, 0.0, 0.0};
  for (double threshold : {0.01, 0.1, 0.3, 0.5}) {
    SCOPED_TRACE(::testing::Message() << "threshold " << threshold);
    views::OffscreenScene scene(views::ViewKind::Workspace, walk.frames, walk.model, 400, 300);
    scene.setSingularThreshold(threshold);
    const auto image = scene.capture();
    vtkRenderer* renderer = scene.find<views::WorkspaceView>()->renderer();
    const auto [straight, folded] = scene.find<views::WorkspaceView>()->bandEdgeRadii();
    const double expected =
        std::sqrt(0.46 * 0.46 + 0.45 * 0.45 + 2 * 0.46 * 0.45 * std::cos(std::asin(threshold)));
    EXPECT_NEAR(straight, expected, 1e-12);
    const double outer = scene.find<views::WorkspaceView>()->ringRadii().second;
    // Above the hip nothing else is drawn: a dash spans 90°–93°, a gap 93°–96°.
    auto polar = [](double r, double degrees) {
      return std::array{r * std::cos(degrees * std::numbers::pi / 180.0),
                        r * std::sin(degrees * std::numbers::pi / 180.0)};
    };
    const auto dash = polar(straight, 91.5), gap = polar(outer, 94.5);
    EXPECT_LT(distance(pixelAt(image, renderer, dash[0], dash[1]), orange), 0.2)
        << "no band edge over the ring";
    EXPECT_LT(distance(pixelAt(image, renderer, gap[0], gap[1]), red), 0.2)
        << "the ring is hidden between the dashes";
    (void)folded;
  }
}

} // namespace
} // namespace gaitscope::testing
