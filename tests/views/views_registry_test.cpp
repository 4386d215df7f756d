// The view interface (view.h) and the view registry (view_registry.h): one row per ViewKind,
// every view made through it and driven as a View, the dashboard's panels in their places,
// and the docs that list the views (docs/views.md's table, every `--view A|B|…` and
// `--mode …` list in README.md and docs/) agreeing with it. No window: no display needed.
#include <algorithm>
#include <filesystem>
#include <regex>
#include <set>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>

#include "gaitscope/analysis/metrics.h"
#include "gaitscope/analysis/realism.h"
#include "gaitscope/io/data_paths.h"
#include "gaitscope_views/atlas_view.h"
#include "gaitscope_views/dashboard.h"
#include "gaitscope_views/detj_field_view.h"
#include "gaitscope_views/gait_chart.h"
#include "gaitscope_views/movement_profile_view.h"
#include "gaitscope_views/normative_chart.h"
#include "gaitscope_views/skeleton_view.h"
#include "gaitscope_views/view_registry.h"
#include "gaitscope_views/workspace_view.h"
#include "shell_support.h"
#include "views_test_support.h"

using namespace gaitscope::solver;
using namespace gaitscope::analysis;

namespace gaitscope::testing {
namespace {

using views::ViewKind;
using views::ViewSubject;
namespace fs = std::filesystem;

// The enum's last value: every kind from 0 to here must have a row.
constexpr int kLastKind = static_cast<int>(ViewKind::Atlas);

views::ViewSource walkSource(const RealismReport* normative = nullptr) {
  return {.frames = defaultWalk().frames, .model = &defaultWalk().model, .normative = normative};
}

const RealismReport& defaultRealism() {
  static const RealismReport report =
      computeRealism(io::loadDefaultNormativeReference(), defaultWalk().frames,
                     computeMetrics(defaultWalk().model, defaultWalk().frames).speed,
                     defaultWalk().model.legLength());
  return report;
}

std::vector<vtkRenderer*> windowRenderers(vtkRenderWindow* window) {
  std::vector<vtkRenderer*> all;
  vtkRendererCollection* renderers = window->GetRenderers();
  renderers->InitTraversal();
  while (vtkRenderer* r = renderers->GetNextItem())
    all.push_back(r);
  return all;
}

TEST(ViewRegistry, EveryKindHasExactlyOneRowWithAUniqueName) {
  std::set<std::string_view> names;
  for (int k = 0; k <= kLastKind; ++k) {
    const auto kind = static_cast<ViewKind>(k);
    const auto rows =
        std::count_if(views::viewRegistry().begin(), views::viewRegistry().end(),
                      [&](const views::ViewRegistration& row) { return row.kind == kind; });
    EXPECT_EQ(rows, 1) << "ViewKind " << k;
    const views::ViewRegistration& row = views::viewRegistration(kind);
    EXPECT_EQ(row.kind, kind);
    EXPECT_FALSE(row.summary.empty()) << row.name;
    EXPECT_NE(row.make, nullptr) << row.name;
    EXPECT_TRUE(names.insert(row.name).second) << "two views named " << row.name;
    EXPECT_EQ(views::toString(kind), row.name);
    EXPECT_EQ(views::parseViewKind(row.name), kind);
  }
  EXPECT_EQ(views::viewRegistry().size(), static_cast<std::size_t>(kLastKind + 1));
  EXPECT_FALSE(views::parseViewKind("Dashboard"));
  EXPECT_FALSE(views::parseViewKind(""));
}

TEST(ViewRegistry, NameListsAreTheTablesRowsInOrder) {
  std::string all, walk, normative;
  for (const views::ViewRegistration& row : views::viewRegistry()) {
    all += (all.empty() ? "" : "|") + std::string(row.name);
    if (row.subject == ViewSubject::Walk)
      walk += (walk.empty() ? "" : "|") + std::string(row.name);
    if (row.normativeMode)
      normative += (normative.empty() ? "" : "|") + std::string(row.name);
  }
  EXPECT_EQ(views::allowedViewKinds(), all);
  EXPECT_EQ(views::viewNames(ViewSubject::Walk), walk);
  EXPECT_EQ(views::normativeViewNames(), normative);
  EXPECT_EQ(views::normativeViewNames(" and "), "dashboard and chart");
  EXPECT_EQ(views::viewNames(ViewSubject::Atlas, ", "), "atlas");
}

TEST(ViewRegistry, MakesEveryWalkViewAndRefusesASourceWithoutWhatItShows) {
  const auto& frames = defaultWalk().frames;
  const int last = static_cast<int>(frames.size()) - 1;
  for (const views::ViewRegistration& row : views::viewRegistry()) {
    if (row.subject != ViewSubject::Walk) {
      EXPECT_THROW(views::makeView(row.kind, walkSource()), std::invalid_argument) << row.name;
      continue;
    }
    EXPECT_THROW(views::makeView(row.kind, {}), std::invalid_argument) << row.name;
    const std::unique_ptr<views::View> view = views::makeView(row.kind, walkSource());
    ASSERT_NE(view, nullptr) << row.name;
    EXPECT_FALSE(view->renderers().empty()) << row.name;
    // Driven through the interface: the frame is clamped, every option taken.
    view->setFrame(last + 1000);
    EXPECT_EQ(view->frame(), last) << row.name;
    view->setFrame(-5);
    EXPECT_EQ(view->frame(), 0) << row.name;
    view->setFrame(40);
    view->setSingularThreshold(0.3);
    view->setDisplayMode(views::DisplayMode::Legs);
    view->setWalkFrameCount(static_cast<int>(frames.size()));
    view->setFrames(std::span(frames).first(30)); // a shorter walk: the index is clamped
    EXPECT_EQ(view->frame(), 29) << row.name;
    EXPECT_FALSE(view->textActors().empty()) << row.name;
  }
}

TEST(ViewRegistry, EachKindMakesItsClassAndTheChartItsNormativeModeWhenAsked) {
  const auto made = [](ViewKind kind, const views::ViewSource& source) {
    return views::makeView(kind, source);
  };
  EXPECT_NE(dynamic_cast<views::Dashboard*>(made(ViewKind::Dashboard, walkSource()).get()),
            nullptr);
  EXPECT_NE(dynamic_cast<views::SkeletonView*>(made(ViewKind::Skeleton, walkSource()).get()),
            nullptr);
  EXPECT_NE(dynamic_cast<views::GaitChart*>(made(ViewKind::Chart, walkSource()).get()), nullptr);
  EXPECT_NE(dynamic_cast<views::DetJFieldView*>(made(ViewKind::DetJ, walkSource()).get()), nullptr);
  EXPECT_NE(dynamic_cast<views::WorkspaceView*>(made(ViewKind::Workspace, walkSource()).get()),
            nullptr);
  const auto normative = made(ViewKind::Chart, walkSource(&defaultRealism()));
  EXPECT_NE(dynamic_cast<views::NormativeChart*>(normative.get()), nullptr);
  // The views without a normative mode ignore the report.
  EXPECT_NE(dynamic_cast<views::DetJFieldView*>(
                made(ViewKind::DetJ, walkSource(&defaultRealism())).get()),
            nullptr);

  // The map is the realism analysis's: made from it alone, a still picture of the whole walk.
  EXPECT_THROW(made(ViewKind::Map, walkSource()), std::invalid_argument);
  const auto map = made(ViewKind::Map, {.normative = &defaultRealism()});
  const auto* profile = dynamic_cast<views::MovementProfileView*>(map.get());
  ASSERT_NE(profile, nullptr);
  EXPECT_DOUBLE_EQ(profile->profile().bars.back().scoreDeg, defaultRealism().scores.gpsDeg);
  EXPECT_EQ(map->renderers().size(), 1u);
  map->setFrame(10);
  EXPECT_EQ(map->frame(), 0);
  EXPECT_FALSE(map->textActors().empty());
  EXPECT_EQ(views::viewRegistration(ViewKind::Map).subject, ViewSubject::Realism);

  const sweep::AtlasTable& atlas = paperAtlas();
  const auto heatMap =
      made(ViewKind::Atlas, {.atlas = &atlas, .atlasMetric = "legs.max.max_stance_slip_m"});
  ASSERT_NE(dynamic_cast<views::AtlasView*>(heatMap.get()), nullptr);
  EXPECT_EQ(heatMap->renderers().size(), 1u);
  heatMap->setFrame(10); // an atlas view shows no walk: the walk calls change nothing
  EXPECT_EQ(heatMap->frame(), 0);
  EXPECT_GE(heatMap->textActors().size(), 3u); // title, note, the vertical key, colour bar
}

TEST(ViewInterface, ViewportWithinMapsAPartOfAnAreaIntoTheWindow) {
  const views::Viewport part{0.25, 0.5, 0.75, 1.0};
  EXPECT_EQ(views::viewportWithin(views::kWholeWindow, part), part); // exactly
  const views::Viewport area{0.0, 0.2, 0.5, 1.0};
  const views::Viewport inside = views::viewportWithin(area, part);
  EXPECT_DOUBLE_EQ(inside[0], 0.125);
  EXPECT_DOUBLE_EQ(inside[1], 0.6);
  EXPECT_DOUBLE_EQ(inside[2], 0.375);
  EXPECT_DOUBLE_EQ(inside[3], 1.0);
  EXPECT_EQ(views::viewportWithin(area, views::kWholeWindow), area);
}

TEST(ViewInterface, TheDashboardPlacesItsPanelsInItsAreaAndFindsThem) {
  views::Dashboard dashboard(defaultWalk().frames, defaultWalk().model);
  // Its panels are the registry's views, found through the interface.
  const std::vector<views::View*> panels = dashboard.children();
  ASSERT_EQ(panels.size(), 4u);
  EXPECT_EQ(views::findView<views::SkeletonView>(dashboard), &dashboard.skeleton());
  EXPECT_EQ(views::findView<views::GaitChart>(dashboard), dashboard.chart());
  EXPECT_EQ(views::findView<views::DetJFieldView>(dashboard), &dashboard.detJField());
  EXPECT_EQ(views::findView<views::WorkspaceView>(dashboard), &dashboard.workspace());
  EXPECT_EQ(views::findView<views::NormativeChart>(dashboard), nullptr);
  EXPECT_EQ(views::findView<views::AtlasView>(dashboard), nullptr);

  // In an area of the window: every renderer inside it, in the order renderers() gives, the
  // views drawn from snapshots first; removed again, the window is as it was.
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> other;
  window->AddRenderer(other);
  const views::Viewport area{0.1, 0.2, 0.7, 1.0};
  dashboard.addToWindow(window, area);
  std::vector<vtkRenderer*> added = windowRenderers(window);
  ASSERT_EQ(added.size(), 7u);
  added.erase(added.begin());
  EXPECT_EQ(added, dashboard.renderers());
  for (vtkRenderer* renderer : added) {
    const double* v = renderer->GetViewport();
    EXPECT_GE(v[0], area[0] - 1e-12);
    EXPECT_GE(v[1], area[1] - 1e-12);
    EXPECT_LE(v[2], area[2] + 1e-12);
    EXPECT_LE(v[3], area[3] + 1e-12);
  }
  std::size_t snapshotViews = 0;
  for (const views::View* panel : panels)
    snapshotViews += panel->drawsFromSnapshot() ? 1 : 0;
  EXPECT_EQ(snapshotViews, 3u); // chart, det J field, workspace map
  for (std::size_t i = 0; i < added.size(); ++i) {
    const bool fromSnapshot = std::any_of(panels.begin(), panels.end(), [&](views::View* p) {
      return p->drawsFromSnapshot() && p->renderers().front() == added[i];
    });
    EXPECT_EQ(fromSnapshot, i < snapshotViews) << "renderer " << i;
  }
  // The skeleton's place: the left half of the top row, mapped into the area.
  const double* skeleton = dashboard.skeleton().renderer()->GetViewport();
  EXPECT_DOUBLE_EQ(skeleton[0], area[0]);
  EXPECT_DOUBLE_EQ(skeleton[2], area[0] + 0.5 * (area[2] - area[0]));
  dashboard.removeFromWindow(window);
  EXPECT_EQ(windowRenderers(window), std::vector<vtkRenderer*>{other});

  // Every panel follows the dashboard's frame and options.
  dashboard.setFrame(123);
  for (const views::View* panel : panels)
    EXPECT_EQ(panel->frame(), 123);
  dashboard.setDisplayMode(views::DisplayMode::Legs);
  EXPECT_EQ(dashboard.skeleton().displayMode(), views::DisplayMode::Legs);
  dashboard.setSingularThreshold(0.25);
  EXPECT_DOUBLE_EQ(dashboard.skeleton().singularThreshold(), 0.25);
}

TEST(ViewInterface, TheNormativeChartTakesOtherFramesOfItsWalk) {
  const auto& frames = defaultWalk().frames;
  views::NormativeChart chart(frames, defaultRealism());
  views::View& view = chart;
  view.setFrame(100);
  const auto before = chart.cursorPercent();
  ASSERT_TRUE(before);
  const std::span<const FrameData> first50 = std::span(frames).first(50);
  view.setFrames(first50); // its strides found again in the first 50 frames
  EXPECT_EQ(view.frame(), 49);
  views::NormativeChart shorter(first50, defaultRealism());
  shorter.setFrame(49);
  EXPECT_EQ(chart.cursorPercent(), shorter.cursorPercent());
  view.setFrames(frames);
  view.setFrame(100);
  EXPECT_EQ(chart.cursorPercent(), before);
}

/// The text between a `<!-- NAME:begin …-->` line and `<!-- NAME:end -->` in `document`.
std::string between(const std::string& document, const std::string& name) {
  const auto start = document.find("<!-- " + name + ":begin");
  const auto end = document.find("<!-- " + name + ":end -->");
  if (start == std::string::npos || end == std::string::npos || end < start)
    return "(no " + name + ":begin / " + name + ":end markers)";
  const auto body = document.find('\n', start) + 1;
  return document.substr(body, end - body);
}

TEST(ViewDocs, TheViewsTableInTheDocsIsTheRegistrys) {
  const std::string docs = readText(fs::path(GAITSCOPE_SOURCE_DIR) / "docs/views.md");
  EXPECT_EQ(between(docs, "views"), views::viewTableMarkdown())
      << "docs/views.md is out of date: put this table between its views:begin and views:end "
         "markers:\n"
      << views::viewTableMarkdown();
}

TEST(ViewDocs, EveryViewAndModeListInTheDocsIsTheCodes) {
  const std::set<std::string> viewLists = {
      views::allowedViewKinds(), views::viewNames(ViewSubject::Walk), views::normativeViewNames()};
  const std::regex list("--(view|mode) ([a-z]+(\\|[a-z]+)+)");
  int found = 0;
  for (const char* name : {"README.md", "docs/views.md", "docs/viewer.md", "docs/atlas.md"}) {
    const std::string text = readText(fs::path(GAITSCOPE_SOURCE_DIR) / name);
    for (auto it = std::sregex_iterator(text.begin(), text.end(), list);
         it != std::sregex_iterator(); ++it, ++found) {
      const std::string flag = (*it)[1], names = (*it)[2];
      if (flag == "mode")
        EXPECT_EQ(names, views::allowedDisplayModes()) << name << ": --mode " << names;
      else
        EXPECT_TRUE(viewLists.count(names))
            << name << ": --view " << names << " is none of the registry's lists ("
            << views::allowedViewKinds() << ", " << views::viewNames(ViewSubject::Walk) << ", "
            << views::normativeViewNames() << ")";
    }
  }
  EXPECT_GE(found, 5); // the synopses of README.md, docs/views.md and docs/viewer.md
}

} // namespace
} // namespace gaitscope::testing
