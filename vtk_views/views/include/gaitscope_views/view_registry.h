#pragma once
/// @file view_registry.h
/// The one table of views: for each ViewKind its `--view` name, what it shows (for
/// `render --help` and docs/views.md), whether it shows a walk or an atlas, whether it has a
/// normative mode, and the factory that makes it. The offscreen scene, the dashboard's panels,
/// `render --view`, its help and messages, and the docs table read it; a new view is one class,
/// one ViewKind, one row here (view_registry.cpp) and one image test line.

#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "gaitscope/analysis/realism.h"
#include "gaitscope/solver/frame.h"
#include "gaitscope/solver/gait_model.h"
#include "gaitscope/sweep/atlas_table.h"
#include "gaitscope_views/view.h"
#include "gaitscope_views/view_options.h"

namespace gaitscope::views {

/// What a view is made of: a walk (frames and model; with `normative`, the chart's normative
/// mode), a walk's realism analysis (`normative`: the Movement Analysis Profile) or an atlas.
/// Everything pointed to must outlive the view (the report is copied).
struct ViewSource {
  std::span<const solver::FrameData> frames{};
  const solver::GaitModel* model = nullptr;
  /// The realism analysis of `frames`: the chart (alone or in the dashboard) shows its
  /// NormativeChart instead of the gait chart (nullptr: the gait chart); the map view draws
  /// its Movement Analysis Profile and needs it.
  const analysis::RealismReport* normative = nullptr;
  const sweep::AtlasTable* atlas = nullptr;
  std::string_view atlasMetric{}; ///< as for AtlasView (an unknown one: AtlasUsageError)
  sweep::AtlasSlice atlasSlice{}; ///< the indices of the keys beyond the first two
};

/// What a view draws: a walk frame by frame, a whole walk's realism analysis against the
/// reference class (a still picture), or an atlas.
enum class ViewSubject { Walk, Realism, Atlas };

/// One row of the table.
struct ViewRegistration {
  ViewKind kind;
  std::string_view name;    ///< `render --view NAME`
  std::string_view summary; ///< what it shows, one line (docs/views.md)
  ViewSubject subject;
  bool normativeMode; ///< reads ViewSource::normative (`render --normative`)
  std::unique_ptr<View> (*make)(const ViewSource& source);
};

/// Every view, in the order of `--view`'s choices.
std::span<const ViewRegistration> viewRegistry();
/// The row of `kind`.
const ViewRegistration& viewRegistration(ViewKind kind);

/// Makes the view of `kind`. Throws std::invalid_argument when `source` lacks what it shows
/// (a walk view without a model, the map without the realism analysis, the atlas view
/// without an atlas).
std::unique_ptr<View> makeView(ViewKind kind, const ViewSource& source);

/// The names of the views of `subject` joined by `separator` ("dashboard|skeleton|…").
std::string viewNames(ViewSubject subject, std::string_view separator = "|");
/// The names of the views with a normative mode, joined by `separator`.
std::string normativeViewNames(std::string_view separator = "|");

/// The views as the Markdown table of docs/views.md (`--view`, what it shows, normative mode).
std::string viewTableMarkdown();

} // namespace gaitscope::views
