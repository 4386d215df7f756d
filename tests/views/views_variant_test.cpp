// The views draw the model's own phases, never the seed's six: for a variant with seven
// phases of unequal length (tests/solver/test_variant/) the chart's bands lie at its
// boundaries and carry its labels (read back from the chart's axes after a render, so it
// needs an X display: xvfb-run), and the dashboard's header names the phase of the frame.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <vtkNew.h>
#include <vtkRenderWindow.h>

#include "gaitscope/solver/walk.h"
#include "gaitscope_views/dashboard.h"
#include "gaitscope_views/gait_chart.h"
#include "gaitscope_views/offscreen.h"
#include "seven_phase_variant.h"

using namespace gaitscope;
using namespace gaitscope::params;
using namespace gaitscope::solver;

namespace {

/// The chart's bands after a render at `width` × `height`.
std::vector<views::PhaseBand> bandsAt(const GaitModel& model, const std::vector<FrameData>& frames,
                                      int width, int height) {
  views::GaitChart chart(frames, model);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(width, height);
  window->AddRenderer(chart.renderer());
  window->Render();
  return chart.phaseBands();
}

/// The bands are the model's phases: at their boundaries, each with its label where all
/// labels fit (`long`) or else its abbreviation.
void expectBandsOfTheModel(const GaitModel& model, int width, int height, bool longLabels) {
  SCOPED_TRACE(std::string(model.variant().name()) + " at " + std::to_string(width) + "x" +
               std::to_string(height));
  const auto frames = simulateWalk(model);
  const auto bands = bandsAt(model, frames, width, height);
  const auto phases = model.cycle().phases();
  ASSERT_EQ(bands.size(), phases.size());
  for (std::size_t k = 0; k < bands.size(); ++k) {
    EXPECT_EQ(bands[k].fromPercent, phases[k].startPercent) << "band " << k;
    EXPECT_EQ(bands[k].toPercent, phases[k].endPercent) << "band " << k;
    EXPECT_EQ(bands[k].label, longLabels ? phases[k].label : phases[k].abbreviation);
  }
}

} // namespace

TEST(VariantChart, BandsLieAtTheVariantsBoundariesWithItsLabels) {
  std::string why;
  ASSERT_TRUE(views::displayAvailable(&why)) << "needs an X display (" << why << ")";
  const GaitModel seven = test_support::sevenPhaseModel();
  ASSERT_EQ(seven.cycle().count(), 7);
  ASSERT_NE(seven.cycle().phase(3).frames, seven.cycle().phase(1).frames);
  expectBandsOfTheModel(seven, 1600, 500, true);
  expectBandsOfTheModel(seven, 420, 300, false);
  // And the seed's six equal bands, "State k" or "Sk", as before.
  const GaitModel seed{GaitParameters{}};
  expectBandsOfTheModel(seed, 1600, 500, true);
  expectBandsOfTheModel(seed, 420, 300, false);
  EXPECT_EQ(seed.cycle().phase(6).label, "State 6");
}

TEST(VariantChart, TheCursorFollowsTheFramesIntoTheHold) {
  const GaitModel model = test_support::sevenPhaseModel();
  const auto frames = simulateWalk(model);
  views::GaitChart chart(frames, model);
  const GaitPhase& hold = model.cycle().phase(3);
  int shown = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (frames[i].state != hold.number)
      continue;
    chart.setFrame(static_cast<int>(i));
    ASSERT_TRUE(chart.cursorPercent());
    EXPECT_EQ(*chart.cursorPercent(), frames[i].cyclePercent);
    EXPECT_GT(*chart.cursorPercent(), hold.startPercent);
    EXPECT_LE(*chart.cursorPercent(), hold.endPercent);
    EXPECT_EQ(chart.displayedCycle(), frames[i].cycle);
    ++shown;
  }
  EXPECT_EQ(shown, model.parameters().cycles * hold.frames);
  // One row per walking frame of the cycle: all seven phases.
  EXPECT_EQ(chart.plottedSampleCount(), model.framesPerCycle());
}

TEST(VariantDashboard, TheHeaderNamesThePhaseOfTheFrame) {
  const GaitModel model = test_support::sevenPhaseModel();
  const auto frames = simulateWalk(model);
  views::Dashboard dashboard(frames, model);
  for (std::size_t i = 1; i < frames.size(); i += 7) {
    dashboard.setFrame(static_cast<int>(i));
    const std::string& label = model.cycle().phaseOf(frames[i])->label;
    EXPECT_NE(dashboard.headerText().find("   " + label + "   "), std::string::npos)
        << dashboard.headerText();
  }
}
