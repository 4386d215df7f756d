// The gait chart's normative mode (normative_chart.h): its cursor from the leg's own strides,
// its legend (GVS values), foot-off marks and ranges against the core's realism report, the
// dashboard showing it in the chart's place, and its image against a looked-at baseline
// (first render and restored from the snapshot). The image tests need an X display.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkRenderWindow.h>
#include <vtkRendererCollection.h>

#include "gaitscope/analysis/gait_events.h"
#include "gaitscope/analysis/metrics.h"
#include "gaitscope/io/data_paths.h"
#include "gaitscope_views/dashboard.h"
#include "gaitscope_views/frame_choice.h"
#include "gaitscope_views/gait_chart.h"
#include "gaitscope_views/normative_chart.h"
#include "gaitscope_views/offscreen.h"
#include "image_compare.h"
#include "views_test_support.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;
using namespace gaitscope::io;

namespace gaitscope::testing {
namespace {

using views::NormativeChart;
using views::NormativePanel;

RealismReport realismOf(const GaitModel& model, const std::vector<FrameData>& frames) {
  return computeRealism(loadDefaultNormativeReference(), frames,
                        computeMetrics(model, frames).speed, model.legLength());
}

const RealismReport& defaultRealism() {
  static const RealismReport report = realismOf(defaultWalk().model, defaultWalk().frames);
  return report;
}

bool contains(const std::vector<std::string>& labels, const std::string& text) {
  for (const std::string& label : labels)
    if (label.find(text) != std::string::npos)
      return true;
  return false;
}

TEST(NormativeChart, CursorIsTheFramesPlaceInTheLegsOwnStride) {
  const DefaultWalk& walk = defaultWalk();
  for (const Side side : {Side::Right, Side::Left}) {
    NormativeChart chart(walk.frames, defaultRealism(), side);
    EXPECT_EQ(chart.leg(), side);
    const GaitEventLog log = detectGaitEvents(walk.frames);
    int strides = 0;
    for (const Stride& stride : log.strides) {
      if (stride.side != side)
        continue;
      ++strides;
      chart.setFrame(stride.strikeFrame);
      ASSERT_TRUE(chart.cursorPercent());
      EXPECT_DOUBLE_EQ(*chart.cursorPercent(), 0.0);
      chart.setFrame(stride.footOffFrame);
      ASSERT_TRUE(chart.cursorPercent());
      EXPECT_NEAR(*chart.cursorPercent(), stride.footOffPercent, 1e-9);
      const int middle = (stride.strikeFrame + stride.nextStrikeFrame) / 2;
      chart.setFrame(middle);
      const FrameData& f = walk.frames[static_cast<std::size_t>(middle)];
      EXPECT_NEAR(*chart.cursorPercent(),
                  100.0 * (f.time - stride.strikeTimeSeconds) / stride.durationSeconds(), 1e-9);
    }
    EXPECT_EQ(strides, 2);
    // Before the leg's first foot strike there is no stride to place the frame in.
    chart.setFrame(0);
    EXPECT_FALSE(chart.cursorPercent());
  }
}

// A render keeps only the frames its picture needs: in a stride that closes after them the
// cursor uses the walk's mean stride duration, the same place in this periodic walk.
TEST(NormativeChart, CursorInAStrideThatClosesAfterTheFrames) {
  const DefaultWalk& walk = defaultWalk();
  NormativeChart full(walk.frames, defaultRealism());
  const std::span<const FrameData> prefix(walk.frames.data(), 120); // ends mid-stride
  NormativeChart partial(prefix, defaultRealism());
  int compared = 0;
  for (int k = 36; k < 120; ++k) {
    full.setFrame(k);
    partial.setFrame(k);
    ASSERT_TRUE(full.cursorPercent()) << k;
    ASSERT_TRUE(partial.cursorPercent()) << k;
    EXPECT_NEAR(*partial.cursorPercent(), *full.cursorPercent(), 1e-9) << k;
    ++compared;
  }
  EXPECT_EQ(compared, 84);
}

TEST(NormativeChart, LegendNamesBothLegsGvsAndTheReferenceAndMarksEveryFootOff) {
  const RealismReport& report = defaultRealism();
  NormativeChart chart(defaultWalk().frames, report);
  const auto thighLabels = chart.legendLabels(NormativePanel::Thigh);
  const auto kneeLabels = chart.legendLabels(NormativePanel::Knee);
  for (const Side side : {Side::Right, Side::Left}) {
    const int s = static_cast<int>(side);
    const char* name = side == Side::Right ? "right" : "left";
    char thigh[64], knee[64];
    std::snprintf(thigh, sizeof thigh, "%s \xce\xb8, GVS %.2f", name, report.scores.gvsThighDeg[s]);
    std::snprintf(knee, sizeof knee, "%s \xce\xb6, GVS %.2f", name, report.scores.gvsKneeDeg[s]);
    EXPECT_TRUE(contains(thighLabels, thigh)) << thigh;
    EXPECT_TRUE(contains(kneeLabels, knee)) << knee;
    char footOff[64];
    std::snprintf(footOff, sizeof footOff, "%s foot off %.0f %%", name,
                  report.footOffPercent(side));
    EXPECT_TRUE(contains(kneeLabels, footOff)) << footOff;
  }
  EXPECT_TRUE(contains(thighLabels, "\"free\" mean \xc2\xb1"
                                    "1 SD"));
  EXPECT_NE(chart.panelTitle(NormativePanel::Thigh).find("hip flexion - pelvic tilt"),
            std::string::npos);
  EXPECT_NE(chart.panelTitle(NormativePanel::Thigh).find("hip flexion SD, a stand-in"),
            std::string::npos)
      << "the thigh SD is labelled as a stand-in";
  EXPECT_TRUE(contains(kneeLabels, "\"free\" mean \xc2\xb1"
                                   "1 SD"));
  EXPECT_NE(chart.panelTitle(NormativePanel::Knee).find("knee flexion"), std::string::npos);
  EXPECT_EQ(thighLabels.size(), 3u) << "two legs and the reference";
  EXPECT_EQ(kneeLabels.size(), 6u) << "two legs, the reference, three foot offs";
  EXPECT_TRUE(contains(kneeLabels, "\"free\" foot off 59 %"));
  EXPECT_EQ(chart.footOffMarksPercent()[0], report.footOffPercent(Side::Right));
  EXPECT_EQ(chart.footOffMarksPercent()[1], report.footOffPercent(Side::Left));
  EXPECT_EQ(chart.footOffMarksPercent()[2], 59.0);
  // Every curve and band lies inside its panel's range.
  const NormalisedCycle& c = report.cycle;
  const auto [thighLow, thighHigh] = chart.angleRangeDeg(NormativePanel::Thigh);
  const auto [kneeLow, kneeHigh] = chart.angleRangeDeg(NormativePanel::Knee);
  for (std::size_t k = 0; k < kOutputCycleSamples; ++k)
    for (int s = 0; s < 2; ++s) {
      EXPECT_LE(thighLow,
                std::min(c.thighDeg[s][k], c.referenceThighMeanDeg[k] - c.referenceThighSdDeg[k]));
      EXPECT_GE(thighHigh,
                std::max(c.thighDeg[s][k], c.referenceThighMeanDeg[k] + c.referenceThighSdDeg[k]));
      EXPECT_LE(kneeLow,
                std::min(c.kneeDeg[s][k], c.referenceKneeMeanDeg[k] - c.referenceKneeSdDeg[k]));
      EXPECT_GE(kneeHigh,
                std::max(c.kneeDeg[s][k], c.referenceKneeMeanDeg[k] + c.referenceKneeSdDeg[k]));
    }
}

TEST(NormativeChart, AWalkWithoutACompleteStrideShowsOnlyTheReference) {
  GaitParameters parameters;
  parameters.cycles = 1;
  const GaitModel model(parameters);
  const std::vector<FrameData> frames = simulateWalk(model);
  NormativeChart chart(frames, realismOf(model, frames));
  EXPECT_FALSE(contains(chart.legendLabels(NormativePanel::Thigh), "GVS"));
  EXPECT_FALSE(contains(chart.legendLabels(NormativePanel::Knee), "right foot off"));
  EXPECT_FALSE(contains(chart.legendLabels(NormativePanel::Knee), "left foot off"));
  EXPECT_TRUE(std::isnan(chart.footOffMarksPercent()[0]));
  EXPECT_TRUE(std::isnan(chart.footOffMarksPercent()[1]));
  EXPECT_TRUE(contains(chart.legendLabels(NormativePanel::Knee), "\"free\" foot off 59 %"));
  for (int k = 0; k < static_cast<int>(frames.size()); k += 7) {
    chart.setFrame(k);
    EXPECT_FALSE(chart.cursorPercent()) << k;
  }
}

TEST(NormativeChart, TheDashboardShowsItInTheChartsPlaceWhenAsked) {
  const DefaultWalk& walk = defaultWalk();
  std::string why;
  ASSERT_TRUE(views::displayAvailable(&why)) << "needs an X display (" << why << ")";
  views::Dashboard plain(walk.frames, walk.model);
  EXPECT_EQ(plain.normativeChart(), nullptr);
  ASSERT_NE(plain.chart(), nullptr);
  views::Dashboard normative(walk.frames, walk.model, &defaultRealism());
  ASSERT_NE(normative.normativeChart(), nullptr);
  EXPECT_EQ(normative.chart(), nullptr); // no gait chart behind it
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  normative.addToWindow(window);
  bool hasNormative = false;
  std::size_t count = 0;
  vtkRendererCollection* renderers = window->GetRenderers();
  renderers->InitTraversal();
  while (vtkRenderer* r = renderers->GetNextItem()) {
    hasNormative = hasNormative || r == normative.normativeChart()->renderer();
    ++count;
  }
  EXPECT_TRUE(hasNormative);
  EXPECT_EQ(count, normative.renderers().size());
  EXPECT_EQ(count, plain.renderers().size());
  normative.setFrame(100);
  EXPECT_EQ(normative.normativeChart()->frame(), 100);
}

// The looked-at baseline: the default walk at 55 % of its first walking cycle (the right
// leg 21 % into its stride), 480×400.
TEST(NormativeChartImage, MatchesBaseline) {
  std::string why;
  ASSERT_TRUE(views::displayAvailable(&why))
      << "image tests need an X display (" << why
      << "); run under xvfb-run -a -s \"-screen 0 1280x1024x24\"";
  const DefaultWalk& walk = defaultWalk();
  const auto frame = views::frameAtCyclePercent(walk.frames, 55.0);
  ASSERT_TRUE(frame);
  views::SceneOptions options;
  options.normative = &defaultRealism();
  views::OffscreenScene scene(views::ViewKind::Chart, walk.frames, walk.model, 480, 400, options);
  ASSERT_NE(scene.find<views::NormativeChart>(), nullptr);
  EXPECT_EQ(scene.find<views::GaitChart>(), nullptr);
  scene.setFrame(*frame);
  EXPECT_TRUE(matchesBaseline(scene.capture(), "NormativeChart"));

  // The same picture after earlier frames, drawn from the snapshot with the cursor over it.
  views::OffscreenScene animated(views::ViewKind::Chart, walk.frames, walk.model, 480, 400,
                                 options);
  for (int earlier : {*frame - 3, *frame - 1}) {
    animated.setFrame(earlier);
    animated.window()->Render();
  }
  animated.setFrame(*frame);
  EXPECT_TRUE(matchesBaseline(animated.capture(), "NormativeChart"));
}

} // namespace
} // namespace gaitscope::testing
