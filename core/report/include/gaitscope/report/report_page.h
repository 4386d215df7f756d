#pragma once
/// @file report_page.h
/// The gait report as one self-contained HTML page: what was walked, the spatiotemporal
/// parameters against the reference class, the Movement Analysis Profile, the kinematics
/// against the normative band, the singular band, the checks and, with an atlas, its heat
/// map. Pictures come in as PNG bytes (inlined as data URIs); styles are inline; no script.
/// Every number read from check's result is printed from check --json (io::checkJson) and
/// carries `data-key` (its dotted path there) and `data-value` (the JSON number exactly);
/// the page's own numbers (configuration values, band time per state, typical scores) carry
/// keys under `config.` and `report.`. The same input gives the same bytes.

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "gaitscope/analysis/band_time.h"
#include "gaitscope/analysis/check.h"
#include "gaitscope/analysis/normative.h"
#include "gaitscope/solver/gait_model.h"

namespace gaitscope::report {

/// A picture of the page.
struct Figure {
  std::string png; ///< the PNG file's bytes
  int widthPx = 0; ///< its size, for the img element (no layout shift)
  int heightPx = 0;
  std::string alt;     ///< what it shows, for readers that cannot see it
  std::string caption; ///< how to read it
};

/// Section 7: an atlas folder and its heat map with the walk marked.
struct AtlasSection {
  std::string folder;  ///< as given on the command line
  std::string summary; ///< one sentence: keys swept, cells, metric
  Figure heatMap;
};

/// Everything the page shows.
struct ReportInput {
  const solver::GaitModel* model = nullptr;      ///< required
  const analysis::CheckResult* result = nullptr; ///< required; realism when the data was read
  /// The reference class the realism was scored against (its speed and foot off), or null.
  const analysis::NormativeClass* referenceClass = nullptr;
  std::string commandLine; ///< how to reproduce the walk (shell-quoted)
  /// Seconds per cycle in the band, by leg and phase of model->cycle() (BandTimeAccumulator).
  analysis::BandTimeByPhase bandTime{};
  std::optional<int> singularEntryFrame; ///< the dashboard's frame: the first entry
  std::optional<Figure> profile;         ///< the Movement Analysis Profile (map view)
  std::optional<Figure> kinematics;      ///< the normative chart, both legs
  std::optional<Figure> dashboard;       ///< at the first entry into the band
  std::optional<Figure> detJ;            ///< the det J field with the trajectory
  std::optional<Figure> workspace;       ///< the workspace map
  std::optional<AtlasSection> atlas;
};

/// Writes the page. Throws std::invalid_argument when model or result is null.
void writeReportPage(std::ostream& out, const ReportInput& input);

} // namespace gaitscope::report
