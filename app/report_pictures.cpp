// The report's pictures: each view in its own offscreen window, encoded as PNG in memory.
#include "report_pictures.h"

#include <string>

#include <vtkImageData.h>

#include "gaitscope/solver/walk.h"
#include "gaitscope_views/atlas_view.h"
#include "gaitscope_views/offscreen.h"

using namespace gaitscope::solver;
using namespace gaitscope::analysis;

namespace gaitscope::app {
namespace {

using views::ViewKind;

struct PictureSpec {
  ViewKind kind;
  int width, height;
  bool normative; ///< the chart (and dashboard) in its normative mode
  std::optional<report::Figure> report::ReportInput::*slot;
  const char* alt;
  const char* caption;
};

report::Figure capture(views::OffscreenScene& scene, int width, int height, const char* alt,
                       const char* caption) {
  return {views::encodePng(scene.capture()), width, height, alt, caption};
}

} // namespace

void renderReportPictures(report::ReportInput& input, const GaitModel& model,
                          std::span<const FrameData> frames, int entryFrame,
                          const RealismReport* realism, void (*progress)(int done)) {
  const PictureSpec specs[] = {
      {ViewKind::Map, 1280, 560, true, &report::ReportInput::profile,
       "The Movement Analysis Profile: bars of the Gait Variable Scores of thigh and knee per "
       "leg and of the sagittal Gait Profile Score, each over the typical healthy score",
       "Bars: the walk's scores (right leg red, left leg blue, the GPS dark grey); grey blocks: "
       "a typical healthy subject's score; dashed: 1.6° above it, the minimal clinically "
       "important difference."},
      {ViewKind::Chart, 1280, 800, true, &report::ReportInput::kinematics,
       "Thigh and knee angles of both legs over the normalised gait cycle against the "
       "reference mean and its one-SD band, with foot-off lines",
       "θ/thigh (upper panel) and ζ/knee (lower panel) of each leg over its own gait cycle: "
       "the right leg solid red, the left dashed blue (over it where they coincide), the "
       "reference mean dashed grey with ±1 SD as the grey band; vertical lines: each leg's foot "
       "off (red dotted, blue dashed) and the reference's (grey dash-dot)."},
      {ViewKind::Dashboard, 1280, 720, false, &report::ReportInput::dashboard,
       "The dashboard: the walking figure, the joint-angle chart, the det J field and the "
       "workspace map at the first entry into the singular band",
       "The walk at its first entry into the singular band: the figure, the angles over the "
       "cycle, det J over the joint angles with the trajectory, the foot's workspace."},
      {ViewKind::DetJ, 960, 540, false, &report::ReportInput::detJ,
       "The det J field over thigh and knee angle with the walk's trajectory through it",
       "det J = u·L·sin ζ over (θ, ζ): the orange band is the singular band (|sin ζ| below "
       "the threshold), the lines are the walk's trajectories of both legs."},
      {ViewKind::Workspace, 960, 540, false, &report::ReportInput::workspace,
       "The foot's workspace around the hip, coloured by |det J|, with the singular band marked",
       "Where the foot can reach around the hip, coloured by |det J|: red rings where det J = "
       "0 (the knee straight or folded), orange dashes at the singular band's edge."},
  };
  int done = 0;
  for (const PictureSpec& spec : specs) {
    if (spec.normative && !realism)
      continue;
    views::SceneOptions options;
    options.normative = spec.normative ? realism : nullptr;
    views::OffscreenScene scene(spec.kind, frames, model, spec.width, spec.height, options);
    scene.setWalkFrameCount(expectedFrameCount(model));
    scene.setFrame(entryFrame);
    input.*spec.slot = capture(scene, spec.width, spec.height, spec.alt, spec.caption);
    progress(++done);
  }
}

report::Figure renderAtlasPicture(const sweep::AtlasTable& atlas, const std::string& metric,
                                  const sweep::AtlasSlice& slice,
                                  const params::GaitParameters& marked) {
  constexpr int kWidth = 1000, kHeight = 700;
  views::OffscreenScene scene(atlas, metric, slice, kWidth, kHeight);
  scene.find<views::AtlasView>()->setCurrentParameters(marked);
  return capture(scene, kWidth, kHeight,
                 "The atlas heat map of the swept keys with this walk's parameters marked",
                 "Each cell is one walk of the sweep, coloured by the metric; the ring marks this "
                 "walk.");
}

} // namespace gaitscope::app
