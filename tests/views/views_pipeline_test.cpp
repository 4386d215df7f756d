// Pipeline facts of the views, without pixels: glyph counts, singular highlights, chart
// cursor and shading, trajectories and field values, each checked against the core's frames
// or an independent derivation. No window is created, so no X display is needed.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "gaitscope_views/dashboard.h"
#include "gaitscope_views/detj_field_view.h"
#include "gaitscope_views/frame_choice.h"
#include "gaitscope_views/gait_chart.h"
#include "gaitscope_views/skeleton_view.h"
#include "gaitscope_views/view_options.h"
#include "gaitscope_views/workspace_view.h"
#include "views_test_support.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;

namespace gaitscope::testing {
namespace {

using views::DisplayMode;
constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr std::array<Side, 2> kSides{Side::Right, Side::Left};

Joint kneeOf(Side side) {
  return side == Side::Right ? Joint::KneeR : Joint::KneeL;
}

int framesWhere(const std::vector<FrameData>& frames, auto predicate) {
  return static_cast<int>(std::count_if(frames.begin(), frames.end(), predicate));
}

TEST(ViewOptions, ParseRoundTripsAndRejectsUnknownNames) {
  for (auto mode : {DisplayMode::Full, DisplayMode::Stick, DisplayMode::Legs})
    EXPECT_EQ(views::parseDisplayMode(views::toString(mode)), mode);
  for (auto kind : {views::ViewKind::Dashboard, views::ViewKind::Skeleton, views::ViewKind::Chart,
                    views::ViewKind::DetJ, views::ViewKind::Workspace, views::ViewKind::Map,
                    views::ViewKind::Atlas})
    EXPECT_EQ(views::parseViewKind(views::toString(kind)), kind);
  EXPECT_FALSE(views::parseDisplayMode("Full"));
  EXPECT_FALSE(views::parseViewKind(""));
  EXPECT_EQ(views::allowedViewKinds(), "dashboard|skeleton|chart|detj|workspace|map|atlas");
}

TEST(SkeletonView, GlyphAndBoneCountsPerDisplayMode) {
  const auto& walk = defaultWalk();
  views::SkeletonView view(walk.frames, walk.model);
  EXPECT_EQ(view.displayMode(), DisplayMode::Full);
  EXPECT_EQ(view.jointGlyphCount(), static_cast<int>(kJointCount));
  EXPECT_EQ(view.boneCount(), static_cast<int>(kBoneCount));
  view.setDisplayMode(DisplayMode::Stick);
  EXPECT_EQ(view.jointGlyphCount(), 13);
  EXPECT_EQ(view.boneCount(), 12);
  view.setDisplayMode(DisplayMode::Legs); // pelvis, 2 × (hip, knee, foot); pelvis–hip, thigh, shank
  EXPECT_EQ(view.jointGlyphCount(), 7);
  EXPECT_EQ(view.boneCount(), 6);
  view.setFrame(40); // counts do not depend on the frame
  EXPECT_EQ(view.jointGlyphCount(), 7);
}

TEST(SkeletonView, HighlightIsPresentExactlyOnTheCoreSingularFrames) {
  const auto& walk = defaultWalk();
  views::SkeletonView view(walk.frames, walk.model);
  int highlightedFrames = 0;
  for (std::size_t i = 0; i < walk.frames.size(); ++i) {
    view.setFrame(static_cast<int>(i));
    const auto joints = view.highlightedJoints();
    for (Side side : kSides) {
      const bool singular = walk.frames[i].leg(side).singular;
      EXPECT_EQ(view.legHighlighted(side), singular) << "frame " << i;
      EXPECT_EQ(std::count(joints.begin(), joints.end(), kneeOf(side)), singular ? 1 : 0)
          << "frame " << i;
    }
    EXPECT_LE(joints.size(), 2u);
    highlightedFrames += !joints.empty();
  }
  // The default walk does pass through the band, and is not singular all the time.
  EXPECT_GT(highlightedFrames, 0);
  EXPECT_LT(highlightedFrames, static_cast<int>(walk.frames.size()));
}

TEST(SkeletonView, ALiveThresholdChangeIsFollowedFromAbsSinKnee) {
  const auto& walk = defaultWalk();
  views::SkeletonView view(walk.frames, walk.model);
  const double threshold = 0.5; // wider than the model's 0.1
  view.setSingularThreshold(threshold);
  EXPECT_EQ(view.singularThreshold(), threshold);
  int differsFromCore = 0;
  for (std::size_t i = 0; i < walk.frames.size(); ++i) {
    view.setFrame(static_cast<int>(i));
    for (Side side : kSides) {
      const LegFrame& leg = walk.frames[i].leg(side);
      EXPECT_EQ(view.legHighlighted(side), leg.absSinKnee < threshold) << "frame " << i;
      differsFromCore += (leg.absSinKnee < threshold) != leg.singular;
    }
  }
  EXPECT_GT(differsFromCore, 0) << "the wider band must catch frames the core did not flag";
}

TEST(SkeletonView, FootTrailsGrowWithTheFrameAndCanBeHidden) {
  const auto& walk = defaultWalk();
  views::SkeletonView view(walk.frames, walk.model);
  view.setFrame(57);
  EXPECT_EQ(view.frame(), 57);
  EXPECT_EQ(view.footTrailPointCount(Side::Right), 58);
  EXPECT_EQ(view.footTrailPointCount(Side::Left), 58);
  view.setFootTrailsVisible(false);
  EXPECT_EQ(view.footTrailPointCount(Side::Right), 0);
  view.setFrame(100000); // clamped to the last frame
  EXPECT_EQ(view.frame(), static_cast<int>(walk.frames.size()) - 1);
}

TEST(GaitChart, CursorAndCycleFollowTheCoreFrames) {
  const auto& walk = defaultWalk();
  views::GaitChart chart(walk.frames, walk.model);
  for (std::size_t i = 0; i < walk.frames.size(); ++i) {
    const FrameData& f = walk.frames[i];
    chart.setFrame(static_cast<int>(i));
    if (f.state == 0) {
      EXPECT_FALSE(chart.cursorPercent().has_value()) << "frame " << i;
      continue;
    }
    ASSERT_TRUE(chart.cursorPercent().has_value()) << "frame " << i;
    EXPECT_DOUBLE_EQ(*chart.cursorPercent(), f.cyclePercent) << "frame " << i;
    EXPECT_EQ(chart.displayedCycle(), f.cycle);
    EXPECT_EQ(chart.plottedSampleCount(), framesWhere(walk.frames, [&](const FrameData& g) {
                return g.state != 0 && g.cycle == f.cycle;
              }));
  }
}

TEST(GaitChart, ShadedIntervalsCoverExactlyTheSingularFramesOfTheCycle) {
  const auto& walk = defaultWalk();
  views::GaitChart chart(walk.frames, walk.model);
  const double halfFrame = 0.5 * 100.0 / walk.model.framesPerCycle();
  const auto frame = views::frameAtCyclePercent(walk.frames, 50.0);
  ASSERT_TRUE(frame);
  chart.setFrame(*frame);
  const int cycle = walk.frames[static_cast<std::size_t>(*frame)].cycle;
  for (Side side : kSides) {
    const auto intervals = chart.shadedIntervals(side);
    EXPECT_FALSE(intervals.empty()) << "each knee straightens at least once per cycle";
    for (const auto& interval : intervals) {
      EXPECT_LT(interval.from, interval.to);
      EXPECT_GE(interval.from, 0.0);
      EXPECT_LE(interval.to, 100.0);
    }
    for (const FrameData& f : walk.frames) {
      if (f.state == 0 || f.cycle != cycle)
        continue;
      const bool inside =
          std::any_of(intervals.begin(), intervals.end(), [&](const auto& interval) {
            return f.cyclePercent >= interval.from && f.cyclePercent <= interval.to;
          });
      EXPECT_EQ(inside, f.leg(side).singular)
          << "frame " << f.frame << " at " << f.cyclePercent << " %";
      // Interval edges sit half a frame outside a singular frame (or at 0 / 100).
    }
    for (const auto& interval : intervals) {
      const bool startsAtSingularFrame =
          std::any_of(walk.frames.begin(), walk.frames.end(), [&](const FrameData& f) {
            return f.state != 0 && f.cycle == cycle && f.leg(side).singular &&
                   std::abs(std::max(0.0, f.cyclePercent - halfFrame) - interval.from) < 1e-9;
          });
      EXPECT_TRUE(startsAtSingularFrame) << "interval from " << interval.from;
    }
  }
  const auto [low, high] = chart.angleRangeDeg();
  for (const FrameData& f : walk.frames)
    for (const LegFrame& leg : f.legs) {
      EXPECT_GE(leg.hipAngle * kDeg, low);
      EXPECT_LE(leg.kneeFlexion * kDeg, high);
    }
}

TEST(GaitChart, ShadingFollowsALiveThreshold) {
  const auto& walk = defaultWalk();
  views::GaitChart chart(walk.frames, walk.model);
  const auto frame = views::frameAtCyclePercent(walk.frames, 50.0);
  chart.setFrame(*frame);
  const auto narrow = chart.shadedIntervals(Side::Right);
  chart.setSingularThreshold(0.5);
  const auto wide = chart.shadedIntervals(Side::Right);
  auto covered = [](const std::vector<views::PercentInterval>& intervals) {
    double sum = 0.0;
    for (const auto& i : intervals)
      sum += i.to - i.from;
    return sum;
  };
  EXPECT_GT(covered(wide), covered(narrow));
}

TEST(DetJFieldView, FieldValuesAreULSinZetaAtSampledPixels) {
  const auto& walk = defaultWalk();
  views::DetJFieldView view(walk.frames, walk.model);
  const double u = walk.model.upperLeg(), L = walk.model.lowerLeg();
  for (double theta : {-60.0, -17.0, 0.0, 33.0, 60.0})
    for (double zeta : {-20.0, -3.0, 0.0, 5.0, 45.0, 90.0, 120.0})
      EXPECT_NEAR(view.fieldValueAt(theta, zeta), u * L * std::sin(zeta / kDeg), 1e-12)
          << "theta " << theta << " zeta " << zeta;
  const int columns =
      static_cast<int>((views::DetJFieldView::kThetaMaxDeg - views::DetJFieldView::kThetaMinDeg) /
                       views::DetJFieldView::kSampleStepDeg) +
      1;
  EXPECT_GE(view.fieldSampleCount(), columns * 2);
}

TEST(DetJFieldView, TrajectoryHasOnePointPerFrameAndTheMarkerFollows) {
  const auto& walk = defaultWalk();
  views::DetJFieldView view(walk.frames, walk.model);
  for (Side side : kSides)
    EXPECT_EQ(view.trajectoryPointCount(side), static_cast<int>(walk.frames.size()));
  for (int k : {0, 37, 150}) {
    view.setFrame(k);
    for (Side side : kSides) {
      const LegFrame& leg = walk.frames[static_cast<std::size_t>(k)].leg(side);
      EXPECT_NEAR(view.currentPointDeg(side).x, leg.hipAngle * kDeg, 1e-9);
      EXPECT_NEAR(view.currentPointDeg(side).y, leg.kneeFlexion * kDeg, 1e-9);
    }
  }
}

TEST(DetJFieldView, BandContourLiesAtAsinThreshold) {
  const auto& walk = defaultWalk();
  views::DetJFieldView view(walk.frames, walk.model);
  for (double threshold : {walk.model.singularThreshold(), 0.3}) {
    view.setSingularThreshold(threshold);
    const double edge = std::asin(threshold) * kDeg;
    const auto zetas = view.bandContourZetaDeg();
    ASSERT_FALSE(zetas.empty());
    for (double zeta : zetas)
      EXPECT_NEAR(std::abs(zeta), edge, 0.05) << "threshold " << threshold;
  }
}

/// Twice the area of the triangle (u, L, r) by Heron's formula = u·L·sin ζ, independent of
/// the law-of-cosines route the view takes.
double twiceTriangleArea(double a, double b, double c) {
  const double s = 0.5 * (a + b + c);
  return 2.0 * std::sqrt(std::max(0.0, s * (s - a) * (s - b) * (s - c)));
}

TEST(WorkspaceView, AbsDetJEqualsTwiceTheLegTriangleArea) {
  const auto& walk = defaultWalk();
  views::WorkspaceView view(walk.frames, walk.model);
  const double u = walk.model.upperLeg(), L = walk.model.lowerLeg(),
               step = views::WorkspaceView::kSampleStep;
  int inReach = 0;
  for (double x = -0.9; x <= 0.9; x += 0.23)
    for (double y = -0.9; y <= 0.9; y += 0.19) {
      // Snap to the grid so the sample is exactly this point.
      const double gx = std::round(x / step) * step, gy = std::round(y / step) * step;
      const double r = std::hypot(gx, gy);
      const double value = view.fieldValueAt(gx, gy);
      if (r > u + L + 1e-9 || r < std::abs(u - L) - 1e-9) {
        EXPECT_TRUE(std::isnan(value)) << gx << ", " << gy;
      } else {
        ++inReach;
        EXPECT_NEAR(value, twiceTriangleArea(u, L, r), 1e-6) << gx << ", " << gy;
      }
    }
  EXPECT_GT(inReach, 20);
  EXPECT_EQ(view.ringRadii(), std::make_pair(std::abs(u - L), u + L));
}

TEST(WorkspaceView, FootPathsHaveOnePointPerFrameAndMarkersSitAtTheFeet) {
  const auto& walk = defaultWalk();
  views::WorkspaceView view(walk.frames, walk.model);
  for (Side side : kSides)
    EXPECT_EQ(view.footPathPointCount(side), static_cast<int>(walk.frames.size()));
  for (int k : {10, 60}) {
    const FrameData& f = walk.frames[static_cast<std::size_t>(k)];
    ASSERT_NEAR(f.heading, 0.0, 1e-12) << "frames chosen before any turn";
    view.setFrame(k);
    // Heading 0: forward is +x, so the sagittal offset is (Δx, Δy).
    const auto right = f.joint(Joint::FootR) - f.joint(Joint::HipR);
    EXPECT_NEAR(view.currentFootPosition(Side::Right).x, right.x, 1e-12);
    EXPECT_NEAR(view.currentFootPosition(Side::Right).y, right.y, 1e-12);
    const auto left = f.joint(Joint::FootL) - f.joint(Joint::HipL);
    EXPECT_NEAR(view.currentFootPosition(Side::Left).x, left.x, 1e-12);
    // And the foot is where the leg's own angles put it: |foot − hip| from the law of cosines.
    const LegFrame& leg = f.leg(Side::Right);
    const double u = walk.model.upperLeg(), L = walk.model.lowerLeg();
    EXPECT_NEAR(std::hypot(right.x, right.y),
                std::sqrt(u * u + L * L + 2 * u * L * std::cos(leg.kneeFlexion)), 1e-6);
  }
}

TEST(Dashboard, ReadoutNamesTheSingularLegsAndTheFrame) {
  const auto& walk = defaultWalk();
  views::Dashboard dashboard(walk.frames, walk.model);
  for (int k : {0, 20, 60, 100}) {
    dashboard.setFrame(k);
    const FrameData& f = walk.frames[static_cast<std::size_t>(k)];
    EXPECT_NE(dashboard.headerText().find("frame " + std::to_string(f.frame) + " /"),
              std::string::npos);
    const std::string readout = dashboard.readoutText();
    const auto leftAt = readout.find("Left leg");
    ASSERT_NE(leftAt, std::string::npos);
    const std::string rightBlock = readout.substr(0, leftAt), leftBlock = readout.substr(leftAt);
    EXPECT_EQ(rightBlock.find("SINGULAR") != std::string::npos, f.leg(Side::Right).singular)
        << "frame " << k;
    EXPECT_EQ(leftBlock.find("SINGULAR") != std::string::npos, f.leg(Side::Left).singular)
        << "frame " << k;
    EXPECT_EQ(dashboard.skeleton().frame(), k);
    EXPECT_EQ(dashboard.detJField().frame(), k);
  }
}

TEST(FrameChoice, FirstSingularEntryFrameAndCyclePercent) {
  const auto& walk = defaultWalk();
  const double threshold = walk.model.singularThreshold();
  const auto entry = views::firstSingularEntryFrame(walk.frames, threshold);
  ASSERT_TRUE(entry);
  // Independently: scan for a knee that is singular now and was not on the frame before.
  int expected = -1;
  for (std::size_t i = 1; i < walk.frames.size() && expected < 0; ++i) {
    for (int side = 0; side < 2 && walk.frames[i].state != 0; ++side) {
      if (walk.frames[i].legs[side].singular && !walk.frames[i - 1].legs[side].singular) {
        expected = static_cast<int>(i);
        break;
      }
    }
  }
  EXPECT_EQ(*entry, expected);
  const FrameData& chosen = walk.frames[static_cast<std::size_t>(*entry)];
  EXPECT_NE(chosen.state, 0);
  // The default walk's first entry is a straightening stance knee while the other swings.
  EXPECT_NE(chosen.leg(Side::Right).singular, chosen.leg(Side::Left).singular);
  EXPECT_FALSE(views::firstSingularEntryFrame(walk.frames, 0.0)); // |sin ζ| < 0 never holds

  const auto mid = views::frameAtCyclePercent(walk.frames, 50.0);
  ASSERT_TRUE(mid);
  EXPECT_NEAR(walk.frames[static_cast<std::size_t>(*mid)].cyclePercent, 50.0,
              100.0 / walk.model.framesPerCycle());
}

} // namespace
} // namespace gaitscope::testing
