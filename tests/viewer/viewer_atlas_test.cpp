// The viewer with an atlas: the state loads a feasible cell's parameters and restarts the
// walk, refuses infeasible cells and walks that stop; in the window, hovering a cell shows
// its values, clicking one loads it, and the panel's ring follows the slider-edited walk.
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include <vtkCommand.h>
#include <vtkRenderWindowInteractor.h>

#include "atlas_support.h"
#include "gaitscope/solver/walk.h"
#include "gaitscope_viewer/viewer_state.h"
#include "gaitscope_viewer/viewer_window.h"
#include "gaitscope_views/atlas_view.h"
#include "gaitscope_views/dashboard.h"
#include "gaitscope_views/offscreen.h"
#include "viewer_test_support.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;

namespace gaitscope::testing {
namespace {

using views::ViewerParameter;
using views::ViewerSelection;
using views::ViewerState;
using views::ViewerWindow;

/// theta_max_deg x step_length with the default corrected solver (the longest steps are
/// infeasible), one cycle per cell.
std::shared_ptr<const AtlasTable> gridAtlas() {
  static const auto table = [] {
    GaitParameters base;
    base.cycles = 1;
    return std::make_shared<const AtlasTable>(
        computeAtlas(base, {"theta_max_deg=15:35:5", "step_length=0.5:0.8:4"}));
  }();
  return table;
}

std::int64_t firstCell(const AtlasTable& atlas, bool feasible) {
  for (std::int64_t cell = 0; cell < atlas.grid.cellCount(); ++cell)
    if (atlas.feasible(cell) == feasible && (!feasible || atlas.completed(cell)))
      return cell;
  ADD_FAILURE() << "no such cell";
  return 0;
}

TEST(ViewerAtlasState, AFeasibleCellReplacesTheWalkAndRestartsIt) {
  const auto atlas = gridAtlas();
  ViewerState state(GaitModel(atlas->grid.base()));
  state.attachAtlas(atlas, kDefaultAtlasMetric);
  state.setFrame(50);
  state.setPlaying(false);
  const auto revision = state.walkRevision();
  const std::int64_t cell = atlas->grid.cellAt({3, 1, 0}); // theta 30, step 0.6
  ASSERT_TRUE(atlas->feasible(cell));
  EXPECT_TRUE(state.loadAtlasCell(cell));
  EXPECT_GT(state.walkRevision(), revision);
  EXPECT_EQ(state.frame(), 0);
  EXPECT_TRUE(state.playing());
  EXPECT_EQ(state.model().parameters().thetaMaxDeg, 30.0);
  EXPECT_EQ(state.model().parameters().stepLength, 0.6);
  EXPECT_EQ(state.model().parameters().cycles, 1);
  const auto expected = simulateWalk(GaitModel(atlas->grid.parametersOf(cell)));
  ASSERT_EQ(state.frameCount(), static_cast<int>(expected.size()));
  EXPECT_EQ(state.frames().back().joint(Joint::Pelvis).x, expected.back().joint(Joint::Pelvis).x);
  EXPECT_NE(state.message().find("theta_max_deg = 30, step_length = 0.6"), std::string::npos)
      << state.message();
}

TEST(ViewerAtlasState, AnInfeasibleCellLeavesTheWalkAndSaysWhy) {
  const auto atlas = gridAtlas();
  ViewerState state(GaitModel(atlas->grid.base()));
  state.attachAtlas(atlas, "speed_m_per_s");
  const auto revision = state.walkRevision();
  const std::int64_t cell = firstCell(*atlas, false);
  EXPECT_FALSE(state.loadAtlasCell(cell));
  EXPECT_EQ(state.walkRevision(), revision);
  EXPECT_TRUE(state.messageIsError());
  EXPECT_NE(state.message().find("infeasible"), std::string::npos);
  EXPECT_NE(state.message().find(atlas->texts[cell].problem), std::string::npos);
  state.selectAtlasCell(cell);
  EXPECT_NE(state.inspectorText().find("infeasible: " + atlas->texts[cell].problem),
            std::string::npos)
      << state.inspectorText();
  EXPECT_EQ(state.inspectorText().find("click: walk"), std::string::npos);
  EXPECT_THROW(state.attachAtlas(atlas, "no_such_metric"), AtlasUsageError);
}

TEST(ViewerAtlasState, AWalkThatStopsIsNotLoaded) {
  GaitParameters base;
  base.solver = SolverMode::Paper;
  base.cycles = 1;
  const auto atlas = std::make_shared<const AtlasTable>(
      computeAtlas(base, {"step_length=0.8:0.8:1", "lean.c2=-1000:-1000:1"}));
  ASSERT_TRUE(atlas->feasible(0));
  ASSERT_FALSE(atlas->completed(0));
  ViewerState state{GaitModel(GaitParameters{})};
  state.attachAtlas(atlas, kDefaultAtlasMetric);
  EXPECT_FALSE(state.loadAtlasCell(0));
  EXPECT_TRUE(state.messageIsError());
  EXPECT_NE(state.message().find("the walk stops"), std::string::npos) << state.message();
}

class ViewerAtlasWindow : public ::testing::Test {
protected:
  void SetUp() override {
    std::string why;
    ASSERT_TRUE(views::displayAvailable(&why)) << "needs an X display (" << why << ")";
    state_ = std::make_unique<ViewerState>(GaitModel(gridAtlas()->grid.base()));
    state_->attachAtlas(gridAtlas(), kDefaultAtlasMetric);
    state_->setPlaying(false);
    views::ViewerOptions options;
    options.width = 1000;
    options.height = 600;
    options.offscreen = true;
    window_ = std::make_unique<ViewerWindow>(*state_, options);
    window_->render();
  }
  void mouse(unsigned long event, std::array<int, 2> at) {
    sendMouse(window_->interactor(), event, at);
  }
  void click(std::array<int, 2> at) { clickAt(window_->interactor(), at); }
  std::unique_ptr<ViewerState> state_;
  std::unique_ptr<ViewerWindow> window_;
};

TEST_F(ViewerAtlasWindow, HoveringACellShowsItsValues) {
  ASSERT_NE(window_->atlasPanel(), nullptr);
  const AtlasTable& atlas = *gridAtlas();
  const std::int64_t cell = atlas.grid.cellAt({1, 2, 0}); // theta 20, step 0.7
  mouse(vtkCommand::MouseMoveEvent, window_->displayPositionOfAtlasCell(cell));
  ASSERT_EQ(state_->selection().kind, ViewerSelection::Kind::AtlasCell);
  EXPECT_EQ(state_->selection().atlasCell, cell);
  const std::string text = window_->inspectorText();
  EXPECT_NE(text.find("theta_max_deg = 20"), std::string::npos) << text;
  EXPECT_NE(text.find("step_length = 0.7"), std::string::npos) << text;
  EXPECT_NE(text.find(std::string(kDefaultAtlasMetric)), std::string::npos) << text;
}

TEST_F(ViewerAtlasWindow, ClickingAFeasibleCellRestartsTheWalkWithItsParameters) {
  const AtlasTable& atlas = *gridAtlas();
  const std::int64_t cell = atlas.grid.cellAt({4, 0, 0}); // theta 35, step 0.5
  ASSERT_TRUE(atlas.feasible(cell));
  state_->setFrame(40);
  window_->render();
  click(window_->displayPositionOfAtlasCell(cell));
  EXPECT_EQ(state_->model().parameters().thetaMaxDeg, 35.0);
  EXPECT_EQ(state_->model().parameters().stepLength, 0.5);
  EXPECT_EQ(state_->frame(), 0);
  EXPECT_EQ(window_->dashboard().frame(), 0);
  // The ring moved onto the clicked cell.
  ASSERT_TRUE(window_->atlasPanel()->markerVisible());
  const glm::dvec2 centre = window_->atlasPanel()->cellCentre(cell);
  EXPECT_NEAR(window_->atlasPanel()->markerPosition().x, centre.x, 1e-12);
  EXPECT_NEAR(window_->atlasPanel()->markerPosition().y, centre.y, 1e-12);

  const std::int64_t infeasible = firstCell(atlas, false);
  const auto revision = state_->walkRevision();
  click(window_->displayPositionOfAtlasCell(infeasible));
  EXPECT_EQ(state_->walkRevision(), revision);
  EXPECT_NE(window_->bannerText().find("infeasible"), std::string::npos) << window_->bannerText();
}

TEST_F(ViewerAtlasWindow, TheRingFollowsTheSliderEditedParameters) {
  const glm::dvec2 before = window_->atlasPanel()->markerPosition();
  ASSERT_TRUE(state_->setParameter(ViewerParameter::ThetaMax, 20.0));
  window_->render();
  const glm::dvec2 after = window_->atlasPanel()->markerPosition();
  const AtlasTable& atlas = *gridAtlas();
  // theta 30 -> 20: two cells to the left, the step length unchanged.
  EXPECT_NEAR(after.x, window_->atlasPanel()->cellCentre(atlas.grid.cellAt({1, 0, 0})).x, 1e-12);
  EXPECT_LT(after.x, before.x);
  EXPECT_EQ(after.y, before.y);
}

} // namespace
} // namespace gaitscope::testing
