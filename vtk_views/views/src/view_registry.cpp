// The table of views (view_registry.h): one row per ViewKind, read by the offscreen scene,
// the dashboard, `render --view` and its help, and docs/views.md's table.
#include "gaitscope_views/view_registry.h"

#include <array>
#include <stdexcept>
#include <string>

#include "gaitscope_views/atlas_view.h"
#include "gaitscope_views/dashboard.h"
#include "gaitscope_views/detj_field_view.h"
#include "gaitscope_views/gait_chart.h"
#include "gaitscope_views/movement_profile_view.h"
#include "gaitscope_views/normative_chart.h"
#include "gaitscope_views/skeleton_view.h"
#include "gaitscope_views/workspace_view.h"

using namespace gaitscope::solver;
using namespace gaitscope::analysis;

namespace gaitscope::views {
namespace {

/// A walk view of type V made from the frames and the model.
template <class V> std::unique_ptr<View> walkView(const ViewSource& source) {
  return std::make_unique<V>(source.frames, *source.model);
}

std::unique_ptr<View> dashboard(const ViewSource& source) {
  return std::make_unique<Dashboard>(source.frames, *source.model, source.normative);
}

std::unique_ptr<View> chart(const ViewSource& source) {
  if (source.normative)
    return std::make_unique<NormativeChart>(source.frames, *source.normative);
  return walkView<GaitChart>(source);
}

std::unique_ptr<View> movementProfile(const ViewSource& source) {
  return std::make_unique<MovementProfileView>(*source.normative);
}

std::unique_ptr<View> atlas(const ViewSource& source) {
  return std::make_unique<AtlasView>(*source.atlas, source.atlasMetric, source.atlasSlice);
}

using enum ViewSubject;

// The order of `--view`'s choices. A new view: one row.
constexpr std::array kViews = {
    ViewRegistration{ViewKind::Dashboard, "dashboard",
                     "the skeleton, the chart, the det J field and the workspace map in one "
                     "window, with a header and a per-leg readout",
                     Walk, true, &dashboard},
    ViewRegistration{ViewKind::Skeleton, "skeleton",
                     "the walking figure from its right side, joints coloured by the knee's "
                     "|sin ζ|, foot trails and velocity ellipses",
                     Walk, false, &walkView<SkeletonView>},
    ViewRegistration{ViewKind::Chart, "chart",
                     "θ and ζ of both legs over the gait cycle, singular intervals shaded; "
                     "normative: both legs against normative data",
                     Walk, true, &chart},
    ViewRegistration{ViewKind::DetJ, "detj",
                     "the (θ, ζ) plane coloured by det J, the singular band and both legs' "
                     "trajectories",
                     Walk, false, &walkView<DetJFieldView>},
    ViewRegistration{ViewKind::Workspace, "workspace",
                     "where the foot reaches around the hip, coloured by |det J|, with the "
                     "singular rings and both feet's paths",
                     Walk, false, &walkView<WorkspaceView>},
    ViewRegistration{ViewKind::Map, "map",
                     "the Movement Analysis Profile: the GVS of thigh θ and knee ζ per leg and "
                     "the GPS as bars against a typical healthy subject's score",
                     Realism, false, &movementProfile},
    ViewRegistration{ViewKind::Atlas, "atlas",
                     "an atlas folder (`--atlas DIR`) as a heat map of one metric over the "
                     "swept keys",
                     Atlas, false, &atlas},
};

std::string joined(std::string_view separator, auto keep) {
  std::string names;
  for (const ViewRegistration& view : kViews) {
    if (!keep(view))
      continue;
    if (!names.empty())
      names += separator;
    names += view.name;
  }
  return names;
}

} // namespace

std::span<const ViewRegistration> viewRegistry() {
  return kViews;
}

const ViewRegistration& viewRegistration(ViewKind kind) {
  for (const ViewRegistration& view : kViews)
    if (view.kind == kind)
      return view;
  throw std::invalid_argument("view kind " + std::to_string(static_cast<int>(kind)) +
                              " has no row in the view registry");
}

std::unique_ptr<View> makeView(ViewKind kind, const ViewSource& source) {
  const ViewRegistration& view = viewRegistration(kind);
  if (view.subject == Walk && !source.model)
    throw std::invalid_argument("the " + std::string(view.name) +
                                " view shows a walk: it needs the frames and the model");
  if (view.subject == Realism && !source.normative)
    throw std::invalid_argument("the " + std::string(view.name) +
                                " view needs the walk's realism analysis");
  if (view.subject == Atlas && !source.atlas)
    throw std::invalid_argument("the atlas view shows an atlas, not a walk");
  return view.make(source);
}

std::string viewNames(ViewSubject subject, std::string_view separator) {
  return joined(separator, [&](const ViewRegistration& view) { return view.subject == subject; });
}

std::string normativeViewNames(std::string_view separator) {
  return joined(separator, [](const ViewRegistration& view) { return view.normativeMode; });
}

std::string viewTableMarkdown() {
  std::string table = "| `--view` | shows | `--normative` |\n|---|---|---|\n";
  for (const ViewRegistration& view : kViews) {
    std::string summary; // a '|' would end the cell
    for (const char c : view.summary)
      summary += c == '|' ? std::string("\\|") : std::string(1, c);
    table.append("| `")
        .append(view.name)
        .append("` | ")
        .append(summary)
        .append(" | ")
        .append(view.normativeMode ? "yes" : "")
        .append(" |\n");
  }
  return table;
}

// view_options.h: the kinds' names are the table's.
const char* toString(ViewKind kind) {
  for (const ViewRegistration& view : kViews)
    if (view.kind == kind)
      return view.name.data(); // the table's literals are NUL-terminated
  return "?";
}

std::optional<ViewKind> parseViewKind(std::string_view text) {
  for (const ViewRegistration& view : kViews)
    if (text == view.name)
      return view.kind;
  return std::nullopt;
}

std::string allowedViewKinds() {
  return joined("|", [](const ViewRegistration&) { return true; });
}

} // namespace gaitscope::views
