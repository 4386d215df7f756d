// The text files of an atlas folder: README.txt and open_in_paraview.py.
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
namespace {

void writeText(const fs::path& path, const std::string& text) {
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

std::string pythonString(std::string_view text) {
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '\\' || c == '"')
      quoted += '\\';
    quoted += c;
  }
  return quoted + "\"";
}

// ParaView 5.11 Python (paraview.simple), after the shared prelude (io::paraviewScriptPrelude);
// the atlas's keys, units and metrics are filled in above both by writeAtlasParaViewScript.
// The body, the opening of the files, then the pipeline on them.
constexpr const char* kScriptBody = R"PY(def title(name, unit):
    return "%s (%s)" % (name, unit) if unit else name


server = option("--connect")  # HOST:PORT of a running pvserver (e.g. mpirun -np 8 pvserver)
if server:
    host, _, port = server.rpartition(":")
    Connect(host or "localhost", int(port or 11111))  # files are read where pvserver runs
paraview.simple._DisableFirstRenderCameraReset()
metric = option("--metric") or DEFAULT_METRIC
leg_max = metric.startswith("legs.max.")
known = set(UNITS) | set("legs.max." + n[len("legs.right."):] for n in UNITS
                         if n.startswith("legs.right."))
if metric not in known:
    sys.exit("open_in_paraview.py: --metric %s: not a column of this atlas; available: %s"
             % (metric, ", ".join(sorted(known))))
unit = UNITS.get(metric) or UNITS.get("legs.right." + metric[len("legs.max."):], "")

)PY";

// How the script opens the files: 1 to 3 keys.
constexpr const char* kScriptOpenImage =
    R"PY(# atlas.pvti: one piece per process that computed it (read in parallel by pvserver);
# --serial reads the single-file atlas.vti instead (the same arrays).
name = "atlas.vti" if "--serial" in (getattr(sys, "argv", None) or []) else "atlas.pvti"
atlas = OpenDataFile(os.path.join(HERE, name))
atlas.UpdatePipeline()
)PY";

// 4 to 6 keys: the collection, its time steps on the time slider.
constexpr const char* kScriptOpenBlocks =
    R"PY(# atlas.pvd: one 3-D block (the first three keys) per value of the 4th key, ParaView's
# time (the time slider scrubs the 4th key), and per combination of the 5th and 6th keys,
# the parts of a time step (Filters > Extract Block picks one).
atlas = OpenDataFile(os.path.join(HERE, "atlas.pvd"))
GetAnimationScene().UpdateAnimationUsingDataTimeSteps()
atlas.UpdatePipeline(atlas.TimestepValues[0] if atlas.TimestepValues else 0.0)
)PY";

constexpr const char* kScriptPipeline = R"PY(coloured = atlas
if leg_max:
    # The larger of the two legs' values (what `gaitscope render --view atlas` shows).
    rest = metric[len("legs.max."):]
    coloured = PythonCalculator(Input=atlas, ArrayName=metric, Expression=(
        'numpy.maximum(inputs[0].PointData["legs.right.%s"], '
        'inputs[0].PointData["legs.left.%s"])' % (rest, rest)))
feasible = Threshold(registrationName="feasible cells", Input=coloured)
feasible.Scalars = ["POINTS", "feasible"]
try:
    feasible.LowerThreshold = 0.5
    feasible.UpperThreshold = 1.0
except AttributeError:  # ParaView before 5.10
    feasible.ThresholdRange = [0.5, 1.0]
boundary = Contour(registrationName="feasibility boundary", Input=atlas)
boundary.ContourBy = ["POINTS", "feasible"]
boundary.Isosurfaces = [0.5]

view = CreateView("RenderView")
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
view.Background = [1.0, 1.0, 1.0]
view.OrientationAxesVisibility = 0
# Each key gets the same length on screen whatever its unit; the axes grid shows the values.
scale = [1.0 / (MAXIMUM[a] - MINIMUM[a]) if a < len(KEYS) and MAXIMUM[a] > MINIMUM[a] else 1.0
         for a in range(3)]
flat = len(KEYS) < 3

grid = Show(atlas, view)
grid.SetRepresentationType("Slice" if flat else "Outline")
grid.ColorArrayName = ["POINTS", ""]
grid.AmbientColor = grid.DiffuseColor = [0.75, 0.75, 0.75]  # infeasible cells: grey
shown = Show(feasible, view)
ColorBy(shown, ("POINTS", metric))
colours = GetColorTransferFunction(metric)
colours.ApplyPreset("Viridis (matplotlib)", True)
colours.NanColor = [0.55, 0.55, 0.55]
shown.SetScalarBarVisibility(view, True)
bar = GetScalarBar(colours, view)
bar.Title = title(metric, unit)
bar.ComponentTitle = ""
line = Show(boundary, view)
line.ColorArrayName = ["POINTS", ""]
line.AmbientColor = line.DiffuseColor = [0.0, 0.0, 0.0]
line.LineWidth = 2.0
for display, lift in ((grid, 0.0), (shown, 0.001), (line, 0.002)):
    display.Scale = scale
    if flat:
        display.Position = [0.0, 0.0, lift]  # boundary over the cells over the grey grid
axes = grid.DataAxesGrid
axes.GridAxesVisibility = 1
axes.XTitle = title(KEYS[0], KEY_UNITS[0])
axes.YTitle = title(KEYS[1], KEY_UNITS[1]) if len(KEYS) > 1 else ""
axes.ZTitle = title(KEYS[2], KEY_UNITS[2]) if len(KEYS) > 2 else ""
for colour in ("XTitleColor", "YTitleColor", "ZTitleColor", "XLabelColor", "YLabelColor",
               "ZLabelColor", "GridColor"):
    setattr(axes, colour, [0.0, 0.0, 0.0])
if flat:
    view.InteractionMode = "2D"
view.ResetCamera(False)
Render(view)

screenshot = option("--screenshot") or os.environ.get("GAITSCOPE_PARAVIEW_SCREENSHOT")
summary = "open_in_paraview.py: %d cells over %s, coloured by %s" % (
    CELLS, " x ".join(KEYS), metric)
if screenshot:
    SaveScreenshot(screenshot, view, ImageResolution=[1000, 700])
    print(summary + ", screenshot " + screenshot)
elif not paraview.fromGUI:
    print(summary + "; run 'paraview --script=%s' for the GUI, or pass --screenshot FILE"
          % os.path.basename(__file__))
)PY";

} // namespace

void writeAtlasParaViewScript(const fs::path& path, const AtlasGrid& grid) {
  std::string text =
      "\"\"\"Open this gaitscope atlas in ParaView 5.11.\n\n"
      "  paraview --script=open_in_paraview.py [--metric NAME]   (GUI)\n"
      "  pvpython open_in_paraview.py --screenshot atlas.png [--metric NAME] [--serial]\n"
      "  pvpython open_in_paraview.py --connect HOST:11111 ...   (on a running pvserver)\n\n"
      "Shows the cells coloured by a metric (default: the larger of the two legs' singular\n"
      "time per cycle), infeasible cells grey, the feasibility boundary black, the axes\n"
      "labelled by the swept keys and their units. Files are found next to this script.\n"
      "\"\"\"\n";
  std::string keys, keyUnits, minimum, maximum;
  for (const SweepAxis& axis : grid.axes()) {
    const std::string separator = keys.empty() ? "" : ", ";
    keys += separator + pythonString(axis.key);
    keyUnits += separator + pythonString(axis.unit);
    minimum += separator + formatAtlasNumber(axis.minimum);
    maximum += separator + formatAtlasNumber(axis.maximum);
  }
  text += "KEYS = [" + keys + "]\nKEY_UNITS = [" + keyUnits + "]\nMINIMUM = [" + minimum +
          "]\nMAXIMUM = [" + maximum + "]\nCELLS = " + std::to_string(grid.cellCount()) +
          "\nDEFAULT_METRIC = " + pythonString(kDefaultAtlasMetric) + "\nUNITS = {\n";
  for (const AtlasColumn& column : atlasValueColumns())
    text += "    " + pythonString(column.name) + ": " + pythonString(column.unit) + ",\n";
  text += "}\n";
  text += "\n";
  text += paraviewScriptPrelude();
  text += kScriptBody;
  text += grid.axes().size() > static_cast<std::size_t>(kMaxImageAxes) ? kScriptOpenBlocks
                                                                       : kScriptOpenImage;
  text += kScriptPipeline;
  writeText(path, text);
}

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
  text += std::to_string(grid.cellCount()) + " cells = " + shape +
          " (the first key varies fastest, in every file).\n";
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
Open in ParaView 5.x:  paraview --script=open_in_paraview.py [--metric NAME]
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
open_in_paraview.py ParaView Python script: the atlas coloured by a metric, infeasible cells
                    grey, the feasibility boundary, axes named by key and unit.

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
        "                    and the problem texts of its cells.\n";
  writeText(path, text);
}

} // namespace gaitscope::views::atlas_detail
