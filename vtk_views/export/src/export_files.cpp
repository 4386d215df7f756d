// The text files of an export: open_in_paraview.py (kept verbatim below) and README.txt.
#include <string>

#include "export_files.h"
#include "export_text.h"
#include "gaitscope/io/paraview_script.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::io;

namespace gaitscope::views::exporting {

namespace {

// ParaView 5.11 Python (paraview.simple). Tested headless by tests/export/export_paraview_test.cpp.
constexpr const char* kParaViewScriptDocstring =
    R"PY("""Open this gaitscope export in ParaView 5.11.

  paraview --script=open_in_paraview.py        (GUI: sets up the layout)
  pvpython open_in_paraview.py --screenshot walk.png [--time SECONDS]
  pvpython open_in_paraview.py --interact      (a plain VTK window, no GUI)

Left: the figure (gait.pvd: skeleton lines and body surfaces) coloured by detJ; NaN (grey)
marks parts without a leg Jacobian. Top right: the det J field over (theta, zeta) in degrees
with both legs' paths (trajectory.vtp; red = right, black = left). Bottom right: theta and
zeta of both legs over time (angles.csv). Files are found next to this script.
"""
)PY";

// The layout, after the shared prelude (io::paraviewScriptPrelude).
constexpr const char* kParaViewScriptBody = R"PY(def here(name):
    return os.path.join(HERE, name)


paraview.simple._DisableFirstRenderCameraReset()

gait = PVDReader(registrationName="gait.pvd", FileName=here("gait.pvd"))
field = XMLImageDataReader(registrationName="detj_field.vti", FileName=[here("detj_field.vti")])
trajectory = XMLPolyDataReader(registrationName="trajectory.vtp",
                               FileName=[here("trajectory.vtp")])
angles = CSVReader(registrationName="angles.csv", FileName=[here("angles.csv")])
rightPath = Threshold(registrationName="right leg path", Input=trajectory)
rightPath.Scalars = ["POINTS", "side"]
rightPath.LowerThreshold = 0
rightPath.UpperThreshold = 0
leftPath = Threshold(registrationName="left leg path", Input=trajectory)
leftPath.Scalars = ["POINTS", "side"]
leftPath.LowerThreshold = 1
leftPath.UpperThreshold = 1

layout = CreateLayout(name="gaitscope")
figureView = CreateView("RenderView")
AssignViewToLayout(view=figureView, layout=layout, hint=0)
layout.SplitHorizontal(0, 0.55)
fieldView = CreateView("RenderView")
AssignViewToLayout(view=fieldView, layout=layout, hint=2)
layout.SplitVertical(2, 0.55)
chartView = CreateView("XYChartView")
AssignViewToLayout(view=chartView, layout=layout, hint=6)

# The figure, coloured by det J (m^2).
figure = Show(gait, figureView)
ColorBy(figure, ("POINTS", "detJ"))
detJColours = GetColorTransferFunction("detJ")
detJColours.ApplyPreset("Viridis (matplotlib)", True)
detJColours.NanColor = [0.6, 0.6, 0.6]
figure.LineWidth = 3.0
figure.SetScalarBarVisibility(figureView, True)
figureView.OrientationAxesVisibility = 1
figureView.Background = [0.12, 0.12, 0.16]
try:
    figureView.UseColorPaletteForBackground = 0
    fieldView.UseColorPaletteForBackground = 0
except AttributeError:
    pass

# The det J field with the trajectory on top (z = 0 plane, degrees on both axes).
fieldDisplay = Show(field, fieldView)
fieldDisplay.SetRepresentationType("Slice")
ColorBy(fieldDisplay, ("POINTS", "detJ"))
fieldDisplay.SetScalarBarVisibility(fieldView, False)  # same colours as the figure's bar
for path, colour, lift in ((rightPath, [0.9, 0.1, 0.1], 0.2), (leftPath, [0.0, 0.0, 0.0], 0.1)):
    pathDisplay = Show(path, fieldView)
    pathDisplay.ColorArrayName = ["POINTS", ""]
    pathDisplay.AmbientColor = colour
    pathDisplay.DiffuseColor = colour
    pathDisplay.LineWidth = 2.0
    pathDisplay.Position = [0.0, 0.0, lift]  # just above the field, right leg on top
fieldView.InteractionMode = "2D"
fieldView.AxesGrid.Visibility = 1
fieldView.AxesGrid.XTitle = "theta (deg)"
fieldView.AxesGrid.YTitle = "zeta (deg)"
fieldView.OrientationAxesVisibility = 0
fieldView.Background = [1.0, 1.0, 1.0]

# theta / zeta of both legs over time.
chart = Show(angles, chartView)
chart.UseIndexForXAxis = 0
chart.XArrayName = "time"
chart.SeriesVisibility = ["theta_r_deg", "zeta_r_deg", "theta_l_deg", "zeta_l_deg"]
chartView.LeftAxisTitle = "angle (deg)"
chartView.BottomAxisTitle = "time (s)"
chartView.ChartTitle = "theta and zeta of both legs"
for prefix in ("ChartTitle", "LeftAxisTitle", "BottomAxisTitle", "Legend"):
    setattr(chartView, prefix + "FontSize", 12)

scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
times = list(gait.TimestepValues) if gait.TimestepValues else [0.0]
requested = option("--time")
scene.AnimationTime = float(requested) if requested is not None else times[len(times) // 2]

# Camera: side view from the walker's right (+z), y up, the whole walk in view.
figureView.ResetCamera(False)
figureView.CameraViewUp = [0.0, 1.0, 0.0]
focal = figureView.CameraFocalPoint
figureView.CameraPosition = [focal[0], focal[1], focal[2] + 6.0]
figureView.ResetCamera(False)
fieldView.ResetCamera(False)
Render(figureView)
Render(fieldView)
Render(chartView)

screenshot = option("--screenshot") or os.environ.get("GAITSCOPE_PARAVIEW_SCREENSHOT")
if screenshot:
    SaveScreenshot(screenshot, layout, SaveAllViews=1, ImageResolution=[1200, 700])
    print("open_in_paraview.py: %d time steps, screenshot %s" % (len(times), screenshot))
elif not paraview.fromGUI:
    if "--interact" in (getattr(sys, "argv", None) or []):
        Interact(figureView)
    else:
        print("open_in_paraview.py: loaded %d time steps from %s; run it with "
              "'paraview --script=%s' for the GUI, or pass --screenshot FILE"
              % (len(times), HERE, os.path.basename(__file__)))
)PY";

} // namespace

void writeParaViewScript(const std::filesystem::path& path) {
  CheckedFile file(path);
  file.write(kParaViewScriptDocstring);
  file.write(paraviewScriptPrelude());
  file.write(kParaViewScriptBody);
  file.close();
}

void writeReadme(const std::filesystem::path& path, const GaitModel& model, int frames, int every,
                 bool ascii, const std::string& gaitEvents) {
  const GaitParameters& p = model.parameters();
  std::string text;
  text += "gaitscope export\n================\n\n";
  text += "Frames: " + std::to_string(frames) + ", time step " + formatNumber(p.timeStep) +
          " s; thigh u = " + formatNumber(p.upperLegLength) +
          " m, shank L = " + formatNumber(p.lowerLegLength) + " m, singular when |sin zeta| < " +
          formatNumber(p.singularThreshold) + ".\n";
  text += std::string("VTK files: ") +
          (ascii ? "ASCII XML." : "binary XML, zlib-compressed appended data.") + "\n";
  if (every > 1) {
    const int steps = frames > 0 ? (frames - 1) / every + 1 : 0;
    text += "Exported with --every " + std::to_string(every) +
            ": gait.pvd, frames/ and body/ hold " + std::to_string(steps) + " of the " +
            std::to_string(frames) + " frames\n(frames 0, " + std::to_string(every) + ", " +
            std::to_string(2 * every) +
            ", ...; file names carry the frame number); angles.csv, gait.mot\nand trajectory.vtp "
            "hold every frame.\n";
  }
  text += "\n";
  text += R"TXT(Open in ParaView 5.x:  paraview --script=open_in_paraview.py
(or File > Open gait.pvd, then press Play). Headless: pvpython open_in_paraview.py
--screenshot walk.png. The folder can be moved or zipped: all paths are relative.

Conventions: metres, seconds; angles in degrees in every file (radians inside gaitscope).
World axes: y up, x the walking axis, z to the walker's right when it faces +x; the
ground is y = 0. theta = thigh angle from the downward vertical (+ when the knee is in
front of the hip), zeta = knee flexion >= 0 (angle between thigh and shank).
det J = u*L*sin(zeta) (m^2) of each leg's 2x2 Jacobian; "singular" = |sin zeta| below
the threshold (the straight-knee band where the inverse Jacobian fails). sigma_min,
sigma_max = the singular values of that Jacobian (m/rad): J maps the unit circle of joint
velocities onto the foot velocity ellipse with these semi-axes; sigma_min*sigma_max =
|det J|, and sigma_min -> 0 as the knee straightens.

Files
-----
gait.pvd            ParaView collection: per time step part 0 "skeleton" (frames/) and
                    part 1 "body" (body/); timestep = time in seconds.
frames/frame_N.vtp  Skeleton of frame N: points = the 13 joints in the order of
                    angles.csv (pelvis, hip_r, knee_r, foot_r, hip_l, knee_l, foot_l, neck,
                    head, shoulder_r, hand_r, shoulder_l, hand_l), world coordinates (m);
                    lines = the 12 bones. Point data joint_id, detJ, abs_sin_zeta,
                    singular (hip, knee and foot carry their leg's values; other joints
                    NaN and 0). Cell data bone_id. Field data TimeValue (s), frame, state,
                    cycle, cycle_percent, direction, heading_deg, theta_r_deg, zeta_r_deg,
                    theta_l_deg, zeta_l_deg, detj_r, detj_l, abs_sin_zeta_r/l,
                    singular_r/l, stance_r/l, joint_names, bone_names and
                    sigma_min_r, sigma_max_r, sigma_min_l, sigma_max_l.
body/frame_N.vtp    Body surfaces of frame N (limb tubes, torso box, head sphere): point
                    data detJ and singular (thigh and shank tubes carry their leg's
                    values, the rest NaN and 0), cell data part_id (0-11 = bone_id,
                    12 torso, 13 head), the same field data.
detj_field.vti      The (theta, zeta) plane in degrees (x = theta, y = zeta, z = 0), point
                    data detJ (m^2), abs_sin_zeta, singular (0/1), for these leg lengths
                    and threshold.
trajectory.vtp      Each leg's (theta, zeta) path over that plane (z = 0), one polyline per
                    leg (cell data side: 0 right, 1 left), point data frame, time (s),
                    singular, side.
angles.csv          The per-frame table of `gaitscope simulate --csv` (same columns).
gait.mot            OpenSim motion (inDegrees=yes), coordinate names of OpenSim's gait2392 /
                    Rajagopal models: pelvis_rotation = heading (deg, about +y),
                    pelvis_tx/ty/tz = the pelvis joint (m, OpenSim's ground axes are these
                    world axes), hip_flexion_r/l = theta, knee_angle_r/l = -zeta (negative
                    in flexion). Coordinates not listed keep the model's defaults.
open_in_paraview.py ParaView Python script that sets up the views.
normalised_cycle.csv Each leg's theta and zeta over its gait cycle (foot strike to foot
                    strike), averaged over the complete strides, at cycle_percent 0, 1, ...,
                    100 (columns thigh_right_deg, knee_right_deg, thigh_left_deg,
                    knee_left_deg), with the normative reference's mean and SD
                    (reference_thigh_mean_deg = hip flexion - pelvic tilt, reference_thigh_sd_deg
                    = the hip flexion SD as a stand-in, reference_knee_mean_deg,
                    reference_knee_sd_deg; odd percents interpolated linearly).
)TXT";
  text += gaitEvents;
  CheckedFile file(path);
  file.write(text);
  file.close();
}

} // namespace gaitscope::views::exporting
