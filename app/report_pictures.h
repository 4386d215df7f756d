#pragma once
// Private to the app: the report's pictures, each a view rendered offscreen to PNG bytes.

#include <optional>
#include <span>

#include "gaitscope/analysis/realism.h"
#include "gaitscope/report/report_page.h"
#include "gaitscope/solver/frame.h"
#include "gaitscope/solver/gait_model.h"
#include "gaitscope/sweep/atlas_table.h"

namespace gaitscope::app {

/// The views the page shows, in page order (for the progress line).
inline constexpr int kReportPictures = 5; ///< map, chart, dashboard, det J, workspace

/// Renders the walk's pictures into `input` (profile and kinematics only with `realism`):
/// the dashboard and the det J field and workspace at `entryFrame` of `frames` (the walk's
/// first frames, views::framesForPicture). `progress`
/// is called after each picture with the number done.
void renderReportPictures(report::ReportInput& input, const solver::GaitModel& model,
                          std::span<const solver::FrameData> frames, int entryFrame,
                          const analysis::RealismReport* realism, void (*progress)(int done));

/// The atlas heat map of `metric` on `slice` (as render --view atlas shows it) with `marked`
/// ringed, as a figure.
report::Figure renderAtlasPicture(const sweep::AtlasTable& atlas, const std::string& metric,
                                  const sweep::AtlasSlice& slice,
                                  const params::GaitParameters& marked);

} // namespace gaitscope::app
