// open_in_paraview.py of a 4- to 6-key atlas (atlas.pvd of 3-D blocks): the first three
// keys in 3-D coloured by a metric, the 4th key on ParaView's time slider, the 5th and 6th
// as the parts of a time step. (1 to 3 keys: atlas_script.cpp's heat map.) Run headless by
// tests/atlas/atlas_paraview_test.cpp.
#include <string>
#include <string_view>

#include "atlas_files.h"
#include "gaitscope/io/paraview_script.h"
#include "gaitscope/sweep/atlas_cell.h"
#include "gaitscope/sweep/atlas_table.h"

using namespace gaitscope::sweep;
using namespace gaitscope::io;

namespace fs = std::filesystem;

namespace gaitscope::views::atlas_detail {
namespace {

// ParaView 5.11 Python (paraview.simple), after the shared prelude (io::paraviewScriptPrelude);
// the atlas's keys, units and metrics are filled in above both by writeAtlasBlocksScript.
// The body, the opening of the collection, then the pipeline on its 3-D blocks.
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
feasible = feasible_cells(coloured, "POINTS")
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

void writeAtlasBlocksScript(const fs::path& path, const AtlasGrid& grid) {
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
  text += atlasScriptHelpers();
  text += kScriptBody;
  text += kScriptOpenBlocks;
  text += kScriptPipeline;
  writeAtlasText(path, text);
}

} // namespace gaitscope::views::atlas_detail
