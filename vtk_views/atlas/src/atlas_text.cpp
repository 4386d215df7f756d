// The text files of an atlas folder: README.txt (open_in_paraview.py: atlas_script.cpp).
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "atlas_files.h"
#include "gaitscope/io/output_target.h"
#include "gaitscope/io/paraview_script.h"
#include "gaitscope/sweep/atlas_cell.h"
#include "gaitscope/sweep/atlas_table.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;
using namespace gaitscope::io;

namespace fs = std::filesystem;

namespace gaitscope::views::atlas_detail {

void writeAtlasText(const fs::path& path, const std::string& text) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  const auto fail = [&](int error) {
    throw OutputWriteError("cannot write " + path.string() + ": " +
                           (error ? std::strerror(error) : "write error"));
  };
  if (!file)
    fail(errno);
  const bool written = std::fwrite(text.data(), 1, text.size(), file) == text.size();
  const int error = errno;
  if (std::fclose(file) != 0 || !written)
    fail(written ? errno : error);
}

namespace {

std::string sweepText(const SweepAxis& axis) {
  return axis.key + "=" + formatAtlasNumber(axis.minimum) + ":" + formatAtlasNumber(axis.maximum) +
         ":" + std::to_string(axis.count);
}

/// The step for people (12 significant digits: 0.1, not 0.10000000000000003); the exact
/// values are the CSV's, the VTK spacing is the double.
std::string roundedStep(const SweepAxis& axis) {
  char text[32];
  std::snprintf(text, sizeof text, "%.12g", axis.step());
  return text;
}

} // namespace

void writeAtlasReadme(const fs::path& path, const AtlasGrid& grid, const AtlasCounts& cells,
                      const CheckOptions& check) {
  const auto columns = atlasValueColumns();
  const std::int64_t counts[3] = {cells.feasible, cells.completed, cells.passed};

  std::string text = "gaitscope atlas\n===============\n\n";
  std::string shape, sweeps;
  for (const SweepAxis& axis : grid.axes()) {
    shape += (shape.empty() ? "" : " x ") + std::to_string(axis.count) + " " + axis.key;
    sweeps += " --sweep " + sweepText(axis);
  }
  if (!check.referenceClass.empty())
    sweeps += " --reference " + check.referenceClass;
  if (check.maxGpsDeg)
    sweeps += " --max-gps " + formatAtlasNumber(*check.maxGpsDeg);
  text += std::to_string(grid.cellCount()) + (grid.cellCount() == 1 ? " cell = " : " cells = ") +
          shape + " (the first key varies fastest, in every file).\n";
  text += std::to_string(counts[0]) + " feasible (pass validation), " + std::to_string(counts[1]) +
          " completed (walked to the end), " + std::to_string(counts[2]) +
          " passed (check's verdict).\n\nSwept keys\n----------\n";
  for (const SweepAxis& axis : grid.axes())
    text += "  " + axis.key + ": " + std::to_string(axis.count) + " values from " +
            formatAtlasNumber(axis.minimum) + " to " + formatAtlasNumber(axis.maximum) +
            (axis.count > 1 ? ", step " + roundedStep(axis) : std::string()) +
            (axis.unit.empty() ? "" : " (" + axis.unit + ")") + (axis.integer ? ", integers" : "") +
            "\n";
  text += "\nEvery cell runs what `gaitscope check` runs for the base configuration below with\n"
          "the swept keys set to the cell's values: validation, the whole walk, the metrics";
  if (check.reference)
    text += ",\nthe realism scores against the shipped normative data\n(" +
            (check.referenceClass.empty() ? std::string("the class nearest each walk's speed")
                                          : "class " + check.referenceClass) +
            (check.maxGpsDeg ? "; a cell passes only with a sagittal GPS <= " +
                                   formatAtlasNumber(*check.maxGpsDeg) + " deg"
                             : std::string("; reported, not judged")) +
            ").\n";
  else
    text += " (no realism: the normative data could not be read).\n";
  text += "Made with:  gaitscope atlas" + sweeps +
          " --out DIR\n"
          "and the base configuration as CONFIG or --set key=value.\n\n"
          "Base configuration\n------------------\n";
  for (const std::string& line : configurationLines(grid.base()))
    text += "  " + line + "\n";
  text += R"TXT(
Open in ParaView 5.x:  paraview --script=open_in_paraview.py [--metric NAME] [--slice VALUE]
(or File > Open atlas.pvti). In gaitscope:  gaitscope view --atlas DIR, or
gaitscope render --view atlas --atlas DIR [--metric NAME] --out atlas.png.

Files
-----
atlas.csv           One row per cell, in cell order. Columns: the swept keys, feasible,
                    completed, passed (1/0), problem_key (the configuration key the first
                    problem names, empty if none), problem (the message), then every number
                    of `gaitscope check --json` by its dotted JSON path. Empty fields where a
                    number does not exist (infeasible cells, walks that did not complete).
                    Numbers are the shortest text that reads back to the same double.
atlas.vti           The same grid as VTK image data: point i, j, k = the cell with the
                    i-th, j-th, k-th value of the swept keys (x, y, z); origin = the first
                    values, spacing = the steps (1 for axes not swept). One point array per
                    number of the CSV (flags as UInt8, metrics as Float64, NaN where absent);
                    field data: atlas_keys, atlas_units, atlas_minimum, atlas_maximum,
                    atlas_count, atlas_integer, base_configuration, value_columns,
                    value_units, and per cell problem_key and problem.
atlas.pvti          The same point arrays split into pieces (atlas/atlas_N.vti), one per
                    process that computed the atlas; read in parallel by ParaView's pvserver.
                    These are the only files that depend on the number of processes: the
                    others are identical whatever the thread or process count.
open_in_paraview.py ParaView Python script: the heat map of a metric (a slice of a 3-key
                    atlas), infeasible cells grey, the feasibility boundary, the axes
                    labelled with the keys' values, a titled colour bar.

Columns after the flags (unit)
-------------------------------
)TXT";
  for (std::size_t c = kFirstMetricColumn; c < columns.size(); ++c)
    text += "  " + columns[c].name + (columns[c].unit.empty() ? "" : " (" + columns[c].unit + ")") +
            "\n";
  if (grid.axes().size() > static_cast<std::size_t>(kMaxImageAxes))
    text +=
        "\nThis atlas sweeps " + std::to_string(grid.axes().size()) +
        " keys: instead of atlas.vti and atlas.pvti it has\n"
        "atlas.pvd           A ParaView collection of 3-D blocks (blocks/atlas_I4[_I5[_I6]].vti,\n"
        "                    each laid out as atlas.vti above, over the first three keys): the "
        "4th\n"
        "                    key's value is the block's time step, the 5th and 6th keys' indices\n"
        "                    its part. Each block also has atlas_block (its indices of keys 4-6)\n"
        "                    and the problem texts of its cells.\n"
        "open_in_paraview.py Here it opens atlas.pvd instead of the heat map above: the first\n"
        "                    three keys in 3-D coloured by a metric (--metric NAME; no --slice),\n"
        "                    the 4th key on ParaView's time slider.\n";
  writeAtlasText(path, text);
}

} // namespace gaitscope::views::atlas_detail
