// open_in_paraview.py of an atlas folder: the atlas's keys, values and metrics as Python
// constants, then the shared prelude (io::paraviewScriptPrelude) and the script of
// atlas_script_body.cpp.
// Run headless by tests/atlas/atlas_paraview_test.cpp, which checks its pixels.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "atlas_files.h"
#include "gaitscope/io/paraview_script.h"
#include "gaitscope/sweep/atlas_cell.h"
#include "gaitscope/sweep/atlas_cells.h"
#include "gaitscope/sweep/atlas_table.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;
using namespace gaitscope::io;

namespace fs = std::filesystem;

namespace gaitscope::views::atlas_detail {
namespace {

/// The most value labels on the screenshot's x and y axes (1000 x 700 pixels).
constexpr int kXLabels = 8, kYLabels = 10;

/// Each metric's lowest and highest finite value over every cell (AtlasMetric::value: the
/// larger of its columns, NaN when one is NaN), the store read a chunk at a time.
std::vector<std::array<double, 2>> metricRanges(const AtlasCellStore& store,
                                                const std::vector<AtlasMetric>& metrics) {
  std::vector<std::array<double, 2>> ranges(metrics.size(), {INFINITY, -INFINITY});
  std::set<std::size_t> used;
  for (const AtlasMetric& metric : metrics)
    used.insert(metric.columns.begin(), metric.columns.end());
  AtlasCellReader reader(store);
  const AtlasChunking& chunking = store.chunking();
  std::map<std::size_t, std::vector<double>> chunkColumns;
  std::vector<double> value;
  for (std::int64_t chunk = 0; chunk < chunking.chunks(); ++chunk) {
    const auto count = static_cast<std::size_t>(chunking.count(chunk));
    for (std::size_t column : used) {
      std::vector<double>& values = chunkColumns[column];
      values.resize(count);
      reader.column(column, chunking.first(chunk), chunking.count(chunk), values.data());
    }
    for (std::size_t m = 0; m < metrics.size(); ++m) {
      value = chunkColumns[metrics[m].columns.front()];
      for (std::size_t column : metrics[m].columns)
        for (std::size_t i = 0; i < count; ++i) {
          const double v = chunkColumns[column][i];
          value[i] = std::isnan(v) || std::isnan(value[i]) ? NAN : std::max(value[i], v);
        }
      for (double v : value)
        if (std::isfinite(v))
          ranges[m] = {std::min(ranges[m][0], v), std::max(ranges[m][1], v)};
    }
  }
  return ranges;
}

} // namespace

void writeAtlasParaViewScript(const fs::path& path, const AtlasGrid& grid,
                              const AtlasCellStore& store) {
  if (grid.axes().size() > static_cast<std::size_t>(kMaxImageAxes)) {
    writeAtlasBlocksScript(path, grid);
    return;
  }
  std::string text =
      "\"\"\"Open this gaitscope atlas in ParaView 5.11.\n\n"
      "  paraview --script=open_in_paraview.py [--metric NAME] [--slice VALUE]   (GUI)\n"
      "  pvpython open_in_paraview.py --screenshot atlas.png [--metric NAME] [--slice VALUE]\n"
      "           [--serial]\n"
      "  pvpython open_in_paraview.py --connect HOST:11111 ...   (on a running pvserver)\n\n"
      "A heat map of a metric (default: the larger of the two legs' singular time per cycle)\n"
      "over the first two swept keys, as `gaitscope render --view atlas` draws it: infeasible\n"
      "cells light grey, walks that stopped dark grey, the feasibility boundary black, the\n"
      "axes labelled with the keys' values at the cells' centres, a titled colour bar; a\n"
      "3-key atlas shows one slice of its third key (--slice VALUE, the nearest value).\n"
      "Files are found next to this script. --serial reads atlas.vti instead of atlas.pvti.\n"
      "\"\"\"\n";
  const auto& axes = grid.axes();
  const auto number = [](double value) { return formatAtlasNumber(value); };
  std::vector<std::string> keys, units;
  std::vector<double> minimum, maximum;
  std::vector<int> counts;
  std::vector<std::string> ticks;
  for (std::size_t a = 0; a < axes.size(); ++a) {
    keys.push_back(axes[a].key);
    units.push_back(axes[a].unit);
    minimum.push_back(axes[a].minimum);
    maximum.push_back(axes[a].maximum);
    counts.push_back(axes[a].count);
    std::vector<double> values;
    for (int index : atlasLabelIndices(axes[a].count, a == 0 ? kXLabels : kYLabels))
      values.push_back(axes[a].value(index));
    ticks.push_back(pythonList(values, number));
  }
  // The default slice: the one holding the base configuration (AtlasView::sliceOf).
  const int slice =
      axes.size() < 3
          ? 0
          : static_cast<int>(std::clamp<long>(std::lround(gridPositionOf(grid, grid.base())[2]), 0,
                                              axes[2].count - 1));
  text +=
      "KEYS = " + pythonList(keys, pythonString) +
      "\nKEY_UNITS = " + pythonList(units, pythonString) +
      "\nMINIMUM = " + pythonList(minimum, number) + "\nMAXIMUM = " + pythonList(maximum, number) +
      "\nCOUNTS = " + pythonList(counts, [](int n) { return std::to_string(n); }) +
      "\nTICKS = " + pythonList(ticks, [](const std::string& t) { return t; }) +
      "\nSLICE = " + std::to_string(slice) + "\nCELL_COUNT = " + std::to_string(grid.cellCount()) +
      "\nDEFAULT_METRIC = " + pythonString(kDefaultAtlasMetric) +
      "\n# Every metric: (words, unit, colour scale from, to), as the atlas views show it."
      "\nMETRICS = {\n";
  // The metrics of an atlas of these columns (no values needed for their names and words),
  // each with its colour scale over the whole atlas (so the slices of a 3-key atlas compare).
  const auto columns = atlasValueColumns();
  const AtlasTable table{grid, {columns.begin(), columns.end()}, {}, {}};
  const std::vector<std::string> names = atlasMetricNames(table);
  std::vector<AtlasMetric> metrics;
  for (const std::string& name : names)
    metrics.push_back(findAtlasMetric(table, name));
  const std::vector<std::array<double, 2>> ranges = metricRanges(store, metrics);
  for (std::size_t m = 0; m < metrics.size(); ++m) {
    const auto range = atlasColourRange(ranges[m][0], ranges[m][1]);
    text += "    " + pythonString(names[m]) + ": (" + pythonString(metrics[m].words) + ", " +
            pythonString(metrics[m].unit) + ", " + number(range[0]) + ", " + number(range[1]) +
            "),\n";
  }
  text += "}\n\n";
  text += paraviewScriptPrelude();
  text += atlasScriptHelpers();
  text += atlasScriptBody();
  writeAtlasText(path, text);
}

} // namespace gaitscope::views::atlas_detail
