// The atlas view's pipeline without pixels: cell colours, the feasibility boundary, the
// crosses of walks that stopped, picking, the ring of the current configuration, slices.
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gaitscope_views/atlas_view.h"
#include "views_test_support.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;

namespace gaitscope::testing {
namespace {

using views::AtlasView;

TEST(AtlasView, CellsAreGreyWhenInfeasibleAndCrossedWhenTheWalkStopped) {
  const AtlasTable& atlas = paperAtlas();
  const AtlasView view(atlas, kDefaultAtlasMetric);
  std::optional<std::array<unsigned char, 3>> infeasibleColour, stoppedColour;
  int infeasible = 0, stopped = 0, coloured = 0;
  for (std::int64_t cell = 0; cell < atlas.grid.cellCount(); ++cell) {
    const auto rgb = view.cellColour(cell);
    if (!atlas.feasible(cell)) {
      ++infeasible;
      EXPECT_EQ(rgb, infeasibleColour.value_or(rgb)) << "one grey for every infeasible cell";
      infeasibleColour = rgb;
      EXPECT_TRUE(rgb[0] == rgb[1] && rgb[1] == rgb[2]) << cell;
    } else if (!atlas.completed(cell)) {
      ++stopped;
      EXPECT_EQ(rgb, stoppedColour.value_or(rgb)) << "one colour for every stopped walk";
      stoppedColour = rgb;
    } else {
      ++coloured;
      EXPECT_FALSE(rgb[0] == rgb[1] && rgb[1] == rgb[2])
          << "a metric colour (viridis has no greys) at cell " << cell;
    }
  }
  EXPECT_GT(infeasible, 0);
  EXPECT_GT(stopped, 0);
  EXPECT_GT(coloured, 0);
  EXPECT_NE(infeasibleColour, stoppedColour);
  EXPECT_EQ(view.incompleteMarkCount(), stopped);
}

TEST(AtlasView, TheBoundarySeparatesEveryFeasibleFromEveryInfeasibleNeighbour) {
  const AtlasTable& atlas = paperAtlas();
  const AtlasView view(atlas, kDefaultAtlasMetric);
  const auto d = atlas.grid.dimensions();
  int changes = 0;
  for (int j = 0; j < d[1]; ++j)
    for (int i = 0; i < d[0]; ++i) {
      const bool here = atlas.feasible(atlas.grid.cellAt({i, j, 0}));
      changes += i + 1 < d[0] && here != atlas.feasible(atlas.grid.cellAt({i + 1, j, 0}));
      changes += j + 1 < d[1] && here != atlas.feasible(atlas.grid.cellAt({i, j + 1, 0}));
    }
  EXPECT_GT(changes, 0);
  EXPECT_EQ(view.boundarySegmentCount(), changes);
}

TEST(AtlasView, ColoursSpanTheMetricAndPickingFindsEachCell) {
  const AtlasTable& atlas = paperAtlas();
  const AtlasView view(atlas, "speed_m_per_s");
  double low = INFINITY, high = -INFINITY;
  const std::size_t column = *atlas.column("speed_m_per_s");
  for (std::int64_t cell = 0; cell < atlas.grid.cellCount(); ++cell) {
    const double v = atlas.value(cell, column);
    if (!std::isnan(v))
      low = std::min(low, v), high = std::max(high, v);
    const glm::dvec2 centre = view.cellCentre(cell);
    EXPECT_EQ(view.cellAt(centre.x, centre.y), std::optional<std::int64_t>(cell));
  }
  EXPECT_EQ(view.colourRange(), (std::array<double, 2>{low, high}));
  EXPECT_FALSE(view.cellAt(-0.01, 0.5).has_value());
  EXPECT_FALSE(view.cellAt(0.5, 1.01).has_value());
  EXPECT_EQ(view.metric().unit, "m/s");
}

TEST(AtlasView, TheRingMarksWhereTheParametersLie) {
  const AtlasTable& atlas = paperAtlas();
  AtlasView view(atlas, kDefaultAtlasMetric);
  GaitParameters p = atlas.grid.base();
  p.stepLength = 0.575;        // the fourth value of 0.5:0.8:13
  p.lean.c2DegPerS2 = -1000.0; // the third value of -1200:-400:9
  view.setCurrentParameters(p);
  ASSERT_TRUE(view.markerVisible());
  const glm::dvec2 centre = view.cellCentre(atlas.grid.cellAt({3, 2, 0}));
  EXPECT_NEAR(view.markerPosition().x, centre.x, 1e-12);
  EXPECT_NEAR(view.markerPosition().y, centre.y, 1e-12);
  p.stepLength = 0.5875; // halfway to the next cell
  view.setCurrentParameters(p);
  EXPECT_NEAR(view.markerPosition().x,
              0.5 * (centre.x + view.cellCentre(atlas.grid.cellAt({4, 2, 0})).x), 1e-12);
  p.stepLength = 1.2; // outside the atlas
  view.setCurrentParameters(p);
  EXPECT_FALSE(view.markerVisible());
}

TEST(AtlasView, AThreeKeyAtlasShowsOneSliceOfTheThirdKey) {
  GaitParameters base;
  base.cycles = 1;
  const AtlasTable atlas =
      computeAtlas(base, {"theta_max_deg=20:30:3", "step_length=0.6:0.7:2", "lean.c1=-60:-20:3"});
  GaitParameters p = base;
  p.thetaMaxDeg = 25.0;
  p.stepLength = 0.6;
  p.lean.c1DegPerS = -38.0; // nearest -40: the middle slice
  EXPECT_EQ(AtlasView::sliceOf(atlas, p), (AtlasSlice{1, 0, 0, 0}));
  AtlasView middle(atlas, "frames", {1, 0, 0, 0});
  EXPECT_EQ(middle.slice(), (AtlasSlice{1, 0, 0, 0}));
  EXPECT_EQ(middle.cellAt(middle.cellCentre(0).x, middle.cellCentre(0).y),
            std::optional<std::int64_t>(atlas.grid.cellAt({0, 0, 1})));
  middle.setCurrentParameters(p);
  EXPECT_TRUE(middle.markerVisible());
  AtlasView first(atlas, "frames", {0, 0, 0, 0});
  first.setCurrentParameters(p);
  EXPECT_FALSE(first.markerVisible()) << "the parameters lie on another slice";
}

// One cell (or one value everywhere): the bar spans a little either side of the value, not
// below 0 for a time that is not, with that value its only label.
TEST(AtlasView, AMetricWithOneValueGetsABarAroundThatValue) {
  GaitParameters base;
  base.cycles = 1;
  const AtlasTable one = computeAtlas(base, {"theta_max_deg=30:30:1"});
  const AtlasView view(one, kDefaultAtlasMetric);
  const double value = view.metric().value(one, 0);
  ASSERT_GT(value, 0.0);
  const auto [low, high] = view.colourRange();
  EXPECT_GE(low, 0.0);
  EXPECT_LT(low, value);
  EXPECT_GT(high, value);
  EXPECT_NEAR(0.5 * (low + high), value, 1e-12) << "in the middle of the colours";
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  EXPECT_EQ(view.colourBarLabels(), std::vector<std::string>{text});
  // A zero everywhere: from 0 up.
  const AtlasView zero(one, "legs.right.max_penetration_m");
  if (zero.metric().value(one, 0) == 0.0) {
    EXPECT_EQ(zero.colourRange(), (std::array<double, 2>{0.0, 1.0}));
    EXPECT_EQ(zero.colourBarLabels(), std::vector<std::string>{"0"});
  }
  // Several values: five labels from the lowest to the highest.
  EXPECT_EQ(AtlasView(paperAtlas(), "speed_m_per_s").colourBarLabels().size(), 5u);
}

TEST(AtlasView, AnUnknownMetricListsTheAvailableOnes) {
  try {
    AtlasView view(paperAtlas(), "slip");
    FAIL() << "no error";
  } catch (const AtlasUsageError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("metric 'slip': ", 0), 0u) << e.what();
    EXPECT_EQ(e.input(), AtlasUsageError::Input::Metric);
    EXPECT_NE(std::string(e.what()).find("legs.max.max_stance_slip_m"), std::string::npos);
  }
}

} // namespace
} // namespace gaitscope::testing
