// The atlas heat map legible at every size: at the image tests' sizes, at the viewer's panel
// (a tall, narrow third of 1280x720 … 3840x2160) and for 1-, 2- and 3-key atlases, no two
// texts overlap, each lies inside the viewport, none covers the map, and the map keeps a
// good share of the panel. The axes label values of the grid at their cells' centres (as
// docs/views.md says). Needs an X display (xvfb-run).
#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <vtkCoordinate.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>

#include "gaitscope_views/atlas_view.h"
#include "gaitscope_views/offscreen.h"
#include "views_layout_support.h"
#include "views_test_support.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;

namespace gaitscope::testing {
namespace {

std::array<double, 2> toViewport(vtkRenderer* renderer, glm::dvec2 world) {
  vtkNew<vtkCoordinate> point;
  point->SetCoordinateSystemToWorld();
  point->SetValue(world.x, world.y, 0.0);
  const double* at = point->GetComputedDoubleViewportValue(renderer);
  return {at[0], at[1]};
}

/// The map's box in viewport pixels: cells of the shown slice, the first one's centre half a
/// cell from the lower-left corner (0, 0).
Box mapBox(const views::AtlasView& view) {
  const AtlasTable& atlas = view.atlas();
  const auto d = atlas.grid.dimensions();
  const glm::dvec2 cell =
      2.0 * view.cellCentre(atlas.grid.cellAt(
                {0, 0, view.slice()[0], view.slice()[1], view.slice()[2], view.slice()[3]}));
  const auto a = toViewport(view.renderer(), {0.0, 0.0});
  const auto b = toViewport(view.renderer(), {cell.x * d[0], cell.y * d[1]});
  return {"map", a[0], b[0], a[1], b[1]};
}

const AtlasTable& atlasOf(int keys) {
  static const std::array<AtlasTable, 3> atlases = [] {
    GaitParameters base;
    base.cycles = 1;
    return std::array<AtlasTable, 3>{
        computeAtlas(base, {"theta_max_deg=10:40:31"}),
        computeAtlas(base, {"theta_max_deg=10:60:6", "step_length=0.3:1:8"}),
        computeAtlas(base,
                     {"theta_max_deg=15:35:5", "step_length=0.5:0.8:4", "lean.c2=-700:-400:3"})};
  }();
  return atlases[static_cast<std::size_t>(keys - 1)];
}

class HeatMapLayout : public ::testing::TestWithParam<std::tuple<int, std::array<int, 2>>> {};

TEST_P(HeatMapLayout, TextFitsBesideTheMapWithoutOverlaps) {
  std::string why;
  ASSERT_TRUE(views::displayAvailable(&why)) << "needs an X display (" << why << ")";
  const auto [keys, size] = GetParam();
  const auto [width, height] = size;
  views::OffscreenScene scene(atlasOf(keys), kDefaultAtlasMetric, AtlasSlice{1}, width, height);
  scene.capture();
  const views::AtlasView& view = *scene.find<views::AtlasView>();
  const Box viewport{"viewport", 0.0, static_cast<double>(width), 0.0, static_cast<double>(height)};
  const Box map = mapBox(view);
  EXPECT_TRUE(map.inside(viewport)) << map;
  std::vector<Box> boxes;
  for (vtkTextActor* text : view.textActors())
    if (text->GetInput() && *text->GetInput())
      boxes.push_back(textBox(text, view.renderer()));
  ASSERT_GE(boxes.size(), keys == 1 ? 5u : 8u);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    EXPECT_TRUE(boxes[i].inside(viewport)) << boxes[i] << " leaves " << viewport;
    EXPECT_FALSE(boxes[i].overlaps(map)) << boxes[i] << " covers the map " << map;
    for (std::size_t j = i + 1; j < boxes.size(); ++j)
      EXPECT_FALSE(boxes[i].overlaps(boxes[j])) << boxes[i] << " overlaps " << boxes[j];
  }
  // The map, not the text, takes the panel: a strip most of its width, a square a good
  // share of the smaller side.
  if (keys == 1)
    EXPECT_GT(map.x1 - map.x0, 0.7 * width) << map;
  else
    EXPECT_GT(std::min(map.x1 - map.x0, map.y1 - map.y0), 0.45 * std::min(width, height)) << map;
}

INSTANTIATE_TEST_SUITE_P(
    Views, HeatMapLayout,
    ::testing::Combine(::testing::Values(1, 2, 3),
                       // image tests, render's default, the viewer's panel at 1280x720,
                       // 1600x900 and 3840x2160 (a third of the width, the strip's height off)
                       ::testing::Values(std::array{400, 300}, std::array{600, 450},
                                         std::array{1280, 720}, std::array{435, 576},
                                         std::array{544, 720}, std::array{1306, 1728})),
    [](const auto& info) {
      const auto size = std::get<1>(info.param);
      return std::to_string(std::get<0>(info.param)) + "keys_" + std::to_string(size[0]) + "x" +
             std::to_string(size[1]);
    });

// Each label sits on a cell's centre and reads that cell's value of its key (not a value
// between cells), as many as fit; the first value is always labelled.
TEST(HeatMapAxes, LabelsAreTheValuesOfTheCellsTheySitOn) {
  std::string why;
  ASSERT_TRUE(views::displayAvailable(&why)) << "needs an X display (" << why << ")";
  for (int keys : {1, 2, 3}) {
    const AtlasTable& atlas = atlasOf(keys);
    for (const auto& [width, height] : {std::array{400, 300}, std::array{1280, 720}}) {
      views::OffscreenScene scene(atlas, kDefaultAtlasMetric, AtlasSlice{}, width, height);
      scene.capture();
      const views::AtlasView& view = *scene.find<views::AtlasView>();
      std::array<int, 2> labelled{0, 0};
      bool firstLabelled[2] = {false, false};
      for (const auto& label : view.axisLabels()) {
        const int axis = label.horizontal ? 0 : 1;
        ASSERT_LT(static_cast<std::size_t>(axis), atlas.grid.axes().size());
        const SweepAxis& key = atlas.grid.axes()[static_cast<std::size_t>(axis)];
        bool found = false;
        for (int i = 0; i < key.count && !found; ++i) {
          AtlasIndices at{};
          at[static_cast<std::size_t>(axis)] = i;
          const glm::dvec2 centre = view.cellCentre(atlas.grid.cellAt(at));
          const double along = label.horizontal ? label.world.x : label.world.y;
          if (std::abs(along - (label.horizontal ? centre.x : centre.y)) < 1e-12) {
            found = true;
            EXPECT_EQ(label.text, formatAtlasNumber(key.value(i))) << key.key << " cell " << i;
            firstLabelled[axis] = firstLabelled[axis] || i == 0;
          }
        }
        EXPECT_TRUE(found) << label.text << " is not at a cell centre of " << key.key;
        ++labelled[axis];
      }
      for (std::size_t axis = 0; axis < std::min<std::size_t>(2, atlas.grid.axes().size());
           ++axis) {
        EXPECT_GE(labelled[axis], std::min(2, atlas.grid.axes()[axis].count)) << keys << " keys";
        EXPECT_TRUE(firstLabelled[axis]);
      }
    }
  }
}

} // namespace
} // namespace gaitscope::testing
