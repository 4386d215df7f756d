// The Python of an atlas's open_in_paraview.py after its constants (atlas_script.cpp): it
// reads KEYS, COUNTS, TICKS, METRICS, ... and draws the heat map. Kept apart from the C++
// that writes the constants; the script's pixels are checked by atlas_paraview_test.cpp.
#include "atlas_files.h"

namespace gaitscope::views::atlas_detail {

// Python both atlas scripts define after the shared prelude.
const char* atlasScriptHelpers() {
  return R"PY(def feasible_cells(source, association):
    """The part of `source` whose `feasible` array (on its POINTS or CELLS) is 1."""
    feasible = Threshold(registrationName="feasible cells", Input=source)
    feasible.Scalars = [association, "feasible"]
    try:
        feasible.LowerThreshold = 0.5
        feasible.UpperThreshold = 1.0
    except AttributeError:  # ParaView before 5.10
        feasible.ThresholdRange = [0.5, 1.0]
    return feasible

)PY";
}

// ParaView 5.11 Python (paraview.simple), after the constants, the shared prelude and
// atlasScriptHelpers().
const char* atlasScriptBody() {
  return R"PY(def title(name, unit):
    return "%s (%s)" % (name, unit) if unit else name


argv = getattr(sys, "argv", None) or []
server = option("--connect")  # HOST:PORT of a running pvserver (e.g. mpirun -np 8 pvserver)
if server:
    host, _, port = server.rpartition(":")
    Connect(host or "localhost", int(port or 11111))  # files are read where pvserver runs
paraview.simple._DisableFirstRenderCameraReset()
metric = option("--metric") or DEFAULT_METRIC
if metric not in METRICS:
    sys.exit("open_in_paraview.py: --metric %s: not a metric of this atlas; available: %s"
             % (metric, ", ".join(METRICS)))
words, unit, low, high = METRICS[metric]

# A 3-key atlas shows one slice of its third key: --slice VALUE (the nearest value), by
# default the slice holding the base configuration (as `gaitscope render --view atlas`).
steps = [(MAXIMUM[a] - MINIMUM[a]) / (COUNTS[a] - 1) if COUNTS[a] > 1 else 1.0
         for a in range(len(KEYS))]
layer = SLICE
if option("--slice") is not None:
    text = option("--slice")
    try:
        value = float(text)
    except ValueError:
        value = float("nan")
    if len(KEYS) < 3:
        sys.exit("open_in_paraview.py: --slice %s: this atlas sweeps %d key%s; --slice picks "
                 "a value of the third key of a 3-key atlas"
                 % (text, len(KEYS), "" if len(KEYS) == 1 else "s"))
    if not MINIMUM[2] - steps[2] / 2 <= value <= MAXIMUM[2] + steps[2] / 2:
        sys.exit("open_in_paraview.py: --slice %s: allowed: a value of %s from %s to %s"
                 % (text, KEYS[2], MINIMUM[2], MAXIMUM[2]))
    layer = min(COUNTS[2] - 1, max(0, int(round((value - MINIMUM[2]) / steps[2]))))

# The picture in pixels of the 1000 x 700 screenshot (one world unit is a pixel, (0, 0) the
# map's lower-left corner): the title lines on top, the second key's name above its axis,
# the map with the value labels left of and under it, the colour bar on the right.
SIZE = [1000, 700]
FONT = 16
lines = [title(words, unit) + "   (--metric " + metric + ")"]
if len(KEYS) == 3:
    lines.append("slice %s = %.12g%s (%d of %d)" % (
        KEYS[2], MINIMUM[2] + layer * steps[2], " " + KEY_UNITS[2] if KEY_UNITS[2] else "",
        layer + 1, COUNTS[2]))
lines.append("light grey: infeasible, dark grey: the walk stopped, black line: feasibility "
             "boundary")


def width(text):
    return int(0.6 * FONT * len(text)) + 1  # a sans-serif font's advance, generously


y_labels = max(width("%g" % v) for v in TICKS[1]) if len(KEYS) > 1 else 0
left = 30 + y_labels + 12
right = 200  # the colour bar and its labels
top = 20 + 22 * len(lines) + (34 if len(KEYS) > 1 else 0)
bottom = 80  # the value labels and the first key's name
area = [SIZE[0] - left - right, SIZE[1] - top - bottom]
nx = COUNTS[0]
ny = COUNTS[1] if len(KEYS) > 1 else 1
map_height = area[1] if len(KEYS) > 1 else min(area[1], 160)  # a 1-key atlas is a strip
cell = [float(area[0]) / nx, float(map_height) / ny]
bar_bottom, bar_length = bottom, area[1]
bottom += (area[1] - map_height) // 2  # a strip in the middle

# atlas.pvti: one piece per process that computed it (read in parallel by pvserver);
# --serial reads the single-file atlas.vti instead (the same arrays).
name = "atlas.vti" if "--serial" in argv else "atlas.pvti"
atlas = OpenDataFile(os.path.join(HERE, name))

# Both filters run where the data is (each process on its piece): a point of the atlas (one
# cell's values) becomes a flat rectangle with the metric (NaN where it does not exist) and
# "feasible" as cell data; the boundary is a line between feasible and infeasible neighbours.
READ = """
import numpy
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray
image = self.GetInputDataObject(0, 0)
out = self.GetOutputDataObject(0)
e = image.GetExtent()
def read(name):
    shape = (e[5] - e[4] + 1, e[3] - e[2] + 1, e[1] - e[0] + 1)
    data = vtk_to_numpy(image.GetPointData().GetArray(name)).astype(float).reshape(shape)
    return data[LAYER - e[4] if KEY_COUNT == 3 else 0]
def ids(count, per):
    return (numpy_to_vtk(numpy.arange(0, per * count + 1, per, dtype=numpy.int64), deep=1,
                         array_type=16),
            numpy_to_vtk(numpy.arange(per * count, dtype=numpy.int64), deep=1, array_type=16))
def points(corners):
    result = vtkPoints()
    result.SetData(numpy_to_vtk(numpy.ascontiguousarray(corners.reshape(-1, 3)), deep=1))
    return result
shown = e[1] >= e[0] and (KEY_COUNT < 3 or e[4] <= LAYER <= e[5])
j, i = numpy.mgrid[e[2]:e[3] + 1, e[0]:e[1] + 1].astype(float)
"""
CELLS_SCRIPT = READ + """
if shown:
    if METRIC.startswith("legs.max."):
        rest = METRIC[len("legs.max."):]
        value = numpy.maximum(read("legs.right." + rest), read("legs.left." + rest))
    else:
        value = read(METRIC)
    i, j = i.ravel(), j.ravel()
    out.SetPoints(points(numpy.stack([numpy.stack([(i + a) * CELL[0], (j + b) * CELL[1],
                                                   0.0 * i], axis=1)
                                      for a, b in ((0, 0), (1, 0), (1, 1), (0, 1))], axis=1)))
    quads = vtkCellArray()
    quads.SetData(*ids(len(i), 4))
    out.SetPolys(quads)
    for name, data in ((METRIC, value.ravel()), ("feasible", read("feasible").ravel())):
        array = numpy_to_vtk(numpy.ascontiguousarray(data), deep=1)
        array.SetName(name)
        out.GetCellData().AddArray(array)
"""
BOUNDARY_SCRIPT = READ + """
if shown:
    feasible = read("feasible")
    ends = []
    change = feasible[:, 1:] != feasible[:, :-1]  # between i and i + 1: a vertical line
    x, y = i[:, 1:][change], j[:, 1:][change]
    ends.append(numpy.stack([numpy.stack([x * CELL[0], y * CELL[1], 0 * x], 1),
                             numpy.stack([x * CELL[0], (y + 1) * CELL[1], 0 * x], 1)], 1))
    change = feasible[1:, :] != feasible[:-1, :]  # between j and j + 1: a horizontal line
    x, y = i[1:, :][change], j[1:, :][change]
    ends.append(numpy.stack([numpy.stack([x * CELL[0], y * CELL[1], 0 * x], 1),
                             numpy.stack([(x + 1) * CELL[0], y * CELL[1], 0 * x], 1)], 1))
    segments = numpy.concatenate(ends)
    if len(segments):
        out.SetPoints(points(segments))
        lines = vtkCellArray()
        lines.SetData(*ids(len(segments), 2))
        out.SetLines(lines)
"""
parameters = "METRIC = %r\nLAYER = %d\nKEY_COUNT = %d\nCELL = %r\n" % (
    metric, layer, len(KEYS), cell)
cells = ProgrammableFilter(registrationName="atlas cells", Input=atlas)
cells.OutputDataSetType = "vtkPolyData"
cells.Script = parameters + CELLS_SCRIPT
feasible = feasible_cells(cells, "CELLS")
boundary = ProgrammableFilter(registrationName="feasibility boundary", Input=atlas)
boundary.OutputDataSetType = "vtkPolyData"
boundary.Script = parameters + BOUNDARY_SCRIPT

# One view in a layout of its own (a view outside a layout is drawn at a default size).
layout = CreateLayout(name="gaitscope atlas")
view = CreateView("RenderView")
AssignViewToLayout(view=view, layout=layout, hint=0)
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
view.Background = [1.0, 1.0, 1.0]
view.OrientationAxesVisibility = 0
view.InteractionMode = "2D"

black = [0.0, 0.0, 0.0]
grid = Show(cells, view)
grid.ColorArrayName = ["CELLS", ""]
grid.AmbientColor = grid.DiffuseColor = [0.8, 0.8, 0.8]  # infeasible cells: light grey
shown = Show(feasible, view)
ColorBy(shown, ("CELLS", metric))
colours = GetColorTransferFunction(metric)
colours.ApplyPreset("Viridis (matplotlib)", True)
colours.AutomaticRescaleRangeMode = "Never"  # the whole atlas's range, not the slice's
colours.RescaleTransferFunction(low, high)
colours.NanColor = [0.45, 0.45, 0.48]  # feasible, but the walk stopped: dark grey
line = Show(boundary, view)
line.ColorArrayName = ["POINTS", ""]
line.AmbientColor = line.DiffuseColor = black
line.LineWidth = 2.0
for display, lift in ((grid, -3.0), (shown, -2.0), (line, -1.0)):  # under the axes' ticks
    display.Position = [0.0, 0.0, lift]
    display.Ambient, display.Diffuse = 1.0, 0.0  # flat colours, as the colour bar's

shown.SetScalarBarVisibility(view, True)
bar = GetScalarBar(colours, view)
bar.Title = title(words, unit)
bar.ComponentTitle = ""
bar.WindowLocation = "Any Location"
bar.Orientation = "Vertical"
bar.Position = [float(SIZE[0] - right + 40) / SIZE[0], float(bar_bottom) / SIZE[1]]
bar.ScalarBarLength = float(bar_length) / SIZE[1]
bar.TitleColor = bar.LabelColor = black
bar.TitleFontSize = bar.LabelFontSize = FONT
bar.RangeLabelFormat = "%-#.3g"

# The axes in the keys' values: the grid draws world = DataPosition + DataScale * value, so
# its labels (TICKS: values of cells, at their centres) read in the keys' own units.
axes = view.AxesGrid
axes.Visibility = 1
axes.FacesToRender = 32  # the face nearest the camera (max z), over the cells
axes.AxesToLabel = 3  # its lower x and left y edges
axes.CullFrontface = 0
scale = [cell[0] / steps[0], cell[1] / steps[1] if len(KEYS) > 1 else 1.0, 1.0]
axes.DataScale = scale
axes.DataPosition = [-(MINIMUM[0] - steps[0] / 2) * scale[0],
                     -(MINIMUM[1] - steps[1] / 2) * scale[1] if len(KEYS) > 1 else 0.0, 0.0]
axes.XTitle = title(KEYS[0], KEY_UNITS[0])
axes.YTitle = ""  # above the axis (a horizontal title beside it would crowd its labels)
axes.XAxisUseCustomLabels = axes.YAxisUseCustomLabels = 1
axes.XAxisLabels = TICKS[0]
axes.YAxisLabels = TICKS[1] if len(KEYS) > 1 else []
for part in ("XTitle", "YTitle", "XLabel", "YLabel"):
    setattr(axes, part + "Color", black)
    setattr(axes, part + "FontSize", FONT)
axes.GridColor = black


def text(registration, words, position=None):
    shown = Show(Text(registrationName=registration, Text=words), view)
    shown.Color = black
    shown.FontSize = FONT
    shown.Justification = "Left"
    if position:
        shown.WindowLocation = "Any Location"
        shown.Position = position
    else:
        shown.WindowLocation = "Upper Left Corner"
    return shown


text("title", "\n".join(lines))
if len(KEYS) > 1:
    text("second key", title(KEYS[1], KEY_UNITS[1]),
         [10.0 / SIZE[0], float(SIZE[1] - top + 12) / SIZE[1]])

# The camera: one world unit a pixel, (0, 0) at the map's lower-left corner.
view.CameraParallelProjection = 1
centre = [SIZE[0] / 2.0 - left, SIZE[1] / 2.0 - bottom]
view.CameraFocalPoint = [centre[0], centre[1], 0.0]
view.CameraPosition = [centre[0], centre[1], 1000.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.CameraParallelScale = SIZE[1] / 2.0

screenshot = option("--screenshot") or os.environ.get("GAITSCOPE_PARAVIEW_SCREENSHOT")
summary = "open_in_paraview.py: %d cell%s over %s, coloured by %s" % (
    CELL_COUNT, "" if CELL_COUNT == 1 else "s", " x ".join(KEYS), metric)
if len(KEYS) == 3:
    summary += ", slice %d of %d" % (layer + 1, COUNTS[2])
if screenshot:
    layout.SetSize(SIZE[0], SIZE[1])
    Render(view)
    SaveScreenshot(screenshot, layout, ImageResolution=SIZE)
    print(summary + ", screenshot " + screenshot)
else:
    Render(view)
    if not paraview.fromGUI:
        print(summary + "; run 'paraview --script=%s' for the GUI, or pass --screenshot FILE"
              % os.path.basename(__file__))
)PY";
}

} // namespace gaitscope::views::atlas_detail
