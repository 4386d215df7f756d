"""Run by test_paraview.py in pvbatch: loads the plugin, walks, sets keys, renders."""
import json
import sys

from paraview.simple import *  # noqa: F401,F403

plugin, screenshot = sys.argv[1], sys.argv[2]
# scripts/paraview-gaitscope puts the plugin on PV_PLUGIN_PATH: loaded at start-up.
autoloaded = "GaitscopeWalk" in globals()
if not autoloaded:
    LoadPlugin(plugin, ns=globals())  # noqa: F405
walk = GaitscopeWalk()  # noqa: F405
walk.cycles = 2
walk.step_length = 0.55
walk.UpdatePipelineInformation()
walk.UpdatePipeline(walk.TimestepValues[40])
skeleton = walk.GetDataInformation().GetNumberOfPoints()
field = servermanager.Fetch(walk, idx=1)
result = {"autoloaded": autoloaded, "steps": len(walk.TimestepValues), "points": skeleton,
          "field_points": field.GetNumberOfPoints(),
          "field_arrays": [field.GetPointData().GetArrayName(i)
                           for i in range(field.GetPointData().GetNumberOfArrays())]}
view = CreateRenderView()
view.ViewSize = [640, 480]
view.OrientationAxesVisibility = 0
view.Background = [1, 1, 1]
display = Show(walk, view)
display.SetRepresentationType("Wireframe")
display.LineWidth = 4
ColorBy(display, None)
display.AmbientColor = display.DiffuseColor = [0.8, 0.1, 0.1]
view.CameraPosition = [0.3, 1.0, 5]
view.CameraFocalPoint = [0.3, 1.0, 0]
view.CameraViewUp = [0, 1, 0]
view.ViewTime = walk.TimestepValues[40]
ResetCamera(view)
Render(view)
SaveScreenshot(screenshot, view, ImageResolution=[640, 480])
# An infeasible value: the command line's message, and no data.
walk.step_length = 5.0
walk.UpdatePipelineInformation()
walk.UpdatePipeline()
result["infeasible_points"] = walk.GetDataInformation().GetNumberOfPoints()
print("RESULT " + json.dumps(result), flush=True)
