"""ParaView plugin: the source "Gaitscope Walk" (GaitscopeWalk() in paraview.simple).

Its properties are gaitscope's configuration keys, grouped as in the key table (top-level
keys, lean, body, extended) with the table's ranges and defaults (a dotted key such as
lean.c1 is the property lean_c1; `model` chooses the walking model). Output 0 is the
skeleton as a time series, one time step per frame, with the point, cell and field arrays of
`gaitscope export`'s frames (joint_id, detJ, abs_sin_zeta, singular; bone_id; the CSV's
numbers per frame); output 1 is the det J field of the (theta, zeta) plane (the export's
detj_field.vti). Changing a property walks again; an infeasible value prints the command
line's message to ParaView's output window and produces no data.

The data are built with ParaView's own VTK (vtkmodules) from gaitscope's numpy arrays:
gaitscope's walking part never loads a VTK of its own. ParaView 5.11 with Python 3.11 needs
`inspect.getargspec` restored before plugins load: scripts/paraview-gaitscope does that (see
docs/python.md).
"""

import math
from xml.sax.saxutils import escape

import numpy as np
from paraview.util.vtkAlgorithm import smdomain, smhint, smproperty, smproxy
from vtkmodules.numpy_interface import dataset_adapter as dsa
from vtkmodules.util import numpy_support
from vtkmodules.util.vtkAlgorithm import VTKPythonAlgorithmBase
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringArray
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkDataObject, vtkImageData, vtkPolyData
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline

import gaitscope
from gaitscope import _core

KEYS = gaitscope.keys()
NULL = -1  # a nullable integer key's "null" (its minimum is 1)
FIELD_SPACING_DEG = 0.5  # as the export's det J field
BONES = [(0, 1), (1, 2), (2, 3), (0, 4), (4, 5), (5, 6), (0, 7), (7, 8), (7, 9), (9, 10),
         (7, 11), (11, 12)]  # solver/frame.h kBones
BONE_NAMES = ["pelvis_hip_r", "thigh_r", "shank_r", "pelvis_hip_l", "thigh_l", "shank_l",
              "spine", "neck", "clavicle_r", "arm_r", "clavicle_l", "arm_l"]
LEG_OF_JOINT = {1: "r", 2: "r", 3: "r", 4: "l", 5: "l", 6: "l"}


def property_name(key):
    return key["key"].replace(".", "_")


def _documentation(key):
    unit = f" ({key['unit']})" if key["unit"] else ""
    model = "" if key["model"] == "every model" else f" Read by the {key['model']} model only."
    text = f"{key['key']}{unit}: {key['meaning']}. Allowed: {key['allowed']}.{model}"
    return escape(text, {'"': "&quot;"})  # an XML attribute


def _make_setter(key):
    path = key["key"]

    def setter(self, value):
        if key["kind"] == "word":
            value = key["choices"][int(value)]
        elif key["kind"] == "nullable_integer":
            value = None if int(value) == NULL else int(value)
        elif key["kind"] == "integer":
            value = int(value)
        else:
            value = float(value)
        if self._values.get(path) != value:
            self._values[path] = value
            self._walk = None
            self.Modified()

    setter.__name__ = "Set_" + property_name(key)
    return setter


def _decorated(key):
    """The setter with its ParaView property: the key's kind, default and range."""
    setter = _make_setter(key)
    name, doc = property_name(key), _documentation(key)
    default = key["default"]
    if key["kind"] == "number":
        setter = smdomain.doublerange(min=key["minimum"], max=key["maximum"])(setter)
        return smproperty.doublevector(name=name, label=name, default_values=[default],
                                       documentation=doc)(setter)
    if key["kind"] == "word":
        entries = "".join(f'<Entry value="{i}" text="{c}"/>' for i, c in enumerate(key["choices"]))
        setter = smdomain.xml(f'<EnumerationDomain name="enum">{entries}</EnumerationDomain>')(setter)
        return smproperty.intvector(name=name, label=name,
                                    default_values=[key["choices"].index(default)],
                                    documentation=doc)(setter)
    if key["kind"] == "nullable_integer":
        setter = smdomain.intrange(min=NULL, max=key["maximum"] or 1000)(setter)
        return smproperty.intvector(name=name, label=name,
                                    default_values=[NULL if default is None else default],
                                    documentation=doc + f" {NULL} means null (not set).")(setter)
    setter = smdomain.intrange(min=key["minimum"], max=key["maximum"])(setter)
    return smproperty.intvector(name=name, label=name, default_values=[default],
                                documentation=doc)(setter)


def _groups():
    """PropertyGroup XML: keys without a dot under "walk", the others under their group."""
    groups = {}
    for key in KEYS:
        group = key["key"].split(".")[0] if "." in key["key"] else "walk"
        groups.setdefault(group, []).append(property_name(key))
    return [f'<PropertyGroup label="{group}">' +
            "".join(f'<Property name="{name}"/>' for name in names) + "</PropertyGroup>"
            for group, names in groups.items()]


def _report(message):
    vtkOutputWindow.GetInstance().DisplayErrorText("gaitscope: " + message + "\n")


class _GaitscopeWalkBase(VTKPythonAlgorithmBase):
    def __init__(self):
        VTKPythonAlgorithmBase.__init__(self, nInputPorts=0, nOutputPorts=2,
                                        outputType="vtkPolyData")
        self._values = {k["key"]: k["default"] for k in KEYS}
        self._walk = None
        self._fields = None
        self._error = None

    def FillOutputPortInformation(self, port, info):
        info.Set(vtkDataObject.DATA_TYPE_NAME(), "vtkPolyData" if port == 0 else "vtkImageData")
        return 1

    def overrides(self):
        """The keys whose values differ from the defaults (as --set would give them)."""
        return {k["key"]: self._values[k["key"]] for k in KEYS
                if self._values[k["key"]] != k["default"]}

    def _ensure_walk(self):
        overrides = self.overrides()
        if self._walk is not None or (self._error is not None and self._error[0] == overrides):
            return self._walk is not None
        try:
            self._walk = gaitscope.simulate(overrides=overrides)
            block = _core.simulate(gaitscope._arguments.config_input(None, overrides), True)
            names = [name for name, _ in _core.frame_columns(True)]
            self._fields = {name: block[:, i] for i, name in enumerate(names)}
            self._error = None
        except (gaitscope.ConfigError, gaitscope.WalkError) as error:
            self._walk = None
            self._error = (overrides, str(error))
            _report(str(error))
        return self._walk is not None

    @smproperty.doublevector(name="TimestepValues", information_only="1",
                             si_class="vtkSITimeStepsProperty")
    def GetTimestepValues(self):
        return self._walk["time"].tolist() if self._ensure_walk() else None

    def RequestInformation(self, request, inInfo, outInfo):
        info = outInfo.GetInformationObject(0)
        key = vtkStreamingDemandDrivenPipeline
        info.Remove(key.TIME_STEPS())
        info.Remove(key.TIME_RANGE())
        if self._ensure_walk():
            times = self._walk["time"]
            info.Set(key.TIME_STEPS(), times, len(times))
            info.Set(key.TIME_RANGE(), [times[0], times[-1]], 2)
        return 1

    def _frame_at(self, info):
        times = self._walk["time"]
        key = vtkStreamingDemandDrivenPipeline
        if not info.Has(key.UPDATE_TIME_STEP()):
            return 0
        t = info.Get(key.UPDATE_TIME_STEP())
        return int(np.clip(np.searchsorted(times, t - 1e-9), 0, len(times) - 1))

    def RequestData(self, request, inInfo, outInfo):
        if not self._ensure_walk():
            return 1  # the message is in the output window; no data
        skeleton = vtkPolyData.GetData(outInfo, 0)
        frame = self._frame_at(outInfo.GetInformationObject(0))
        self._skeleton(skeleton, frame)
        self._field(vtkImageData.GetData(outInfo, 1))
        return 1

    def _skeleton(self, out, k):
        walk = self._walk
        data = dsa.WrapDataObject(out)
        points = np.ascontiguousarray(walk.joints[k])
        data.Points = points
        lines = vtkCellArray()
        for a, b in BONES:
            lines.InsertNextCell(2)
            lines.InsertCellPoint(a)
            lines.InsertCellPoint(b)
        out.SetLines(lines)
        data.CellData.append(np.arange(len(BONES), dtype=np.int32), "bone_id")
        det = np.full(13, math.nan)
        abs_sin = np.full(13, math.nan)
        singular = np.zeros(13, dtype=np.int32)
        for joint, side in LEG_OF_JOINT.items():
            det[joint] = walk[f"detj_{side}"][k]
            abs_sin[joint] = self._fields[f"abs_sin_zeta_{side}"][k]
            singular[joint] = walk[f"singular_{side}"][k]
        data.PointData.append(np.arange(13, dtype=np.int32), "joint_id")
        data.PointData.append(det, "detJ")
        data.PointData.append(abs_sin, "abs_sin_zeta")
        data.PointData.append(singular, "singular")
        out.GetPointData().SetActiveScalars("detJ")
        fields = out.GetFieldData()
        for names, array_name in ((walk.joint_names, "joint_names"), (BONE_NAMES, "bone_names")):
            strings = vtkStringArray()
            strings.SetName(array_name)
            for name in names:
                strings.InsertNextValue(name)
            fields.AddArray(strings)
        values = {"TimeValue": walk["time"][k]}
        for name in walk.columns:
            if not name.startswith("branch_") and not name.endswith(("_x", "_y", "_z")):
                values[name] = walk[name][k]
        for name, column in self._fields.items():
            values[name] = column[k]
        for name, value in values.items():
            dtype = np.int32 if float(value).is_integer() and name in (
                "frame", "state", "cycle", "direction", "singular_r", "singular_l", "stance_r",
                "stance_l") else np.float64
            array = numpy_support.numpy_to_vtk(np.array([value], dtype=dtype), deep=1)
            array.SetName(name)
            fields.AddArray(array)

    def _field(self, out):
        """det J over the (theta, zeta) plane, degrees on x and y: the export's range (-60..60,
        0..120) widened in steps of 10 degrees to hold every angle of the walk."""
        walk = self._walk
        theta = np.concatenate([walk["theta_r_deg"], walk["theta_l_deg"]])
        zeta = np.concatenate([walk["zeta_r_deg"], walk["zeta_l_deg"]])
        lo_t = min(-60.0, math.floor(theta.min() / 10) * 10)
        hi_t = max(60.0, math.ceil(theta.max() / 10) * 10)
        lo_z = min(0.0, math.floor(zeta.min() / 10) * 10)
        hi_z = max(120.0, math.ceil(zeta.max() / 10) * 10)
        thetas = lo_t + FIELD_SPACING_DEG * np.arange(round((hi_t - lo_t) / FIELD_SPACING_DEG) + 1)
        zetas = lo_z + FIELD_SPACING_DEG * np.arange(round((hi_z - lo_z) / FIELD_SPACING_DEG) + 1)
        det, abs_sin, singular = _core.detj_field(
            gaitscope._arguments.config_input(None, self.overrides()), list(thetas), list(zetas))
        out.SetOrigin(lo_t, lo_z, 0.0)
        out.SetSpacing(FIELD_SPACING_DEG, FIELD_SPACING_DEG, 1.0)
        out.SetDimensions(len(thetas), len(zetas), 1)
        data = dsa.WrapDataObject(out)
        data.PointData.append(det.ravel(), "detJ")
        data.PointData.append(abs_sin.ravel(), "abs_sin_zeta")
        data.PointData.append(singular.ravel(), "singular")
        out.GetPointData().SetActiveScalars("detJ")


# One property per configuration key, created from the key table.
# (smproxy reads the properties from the class's own members, not its bases')
_members = {"__doc__": __doc__,
            "GetTimestepValues": _GaitscopeWalkBase.__dict__["GetTimestepValues"]}
for _key in KEYS:
    _members["Set_" + property_name(_key)] = _decorated(_key)
GaitscopeWalk = type("GaitscopeWalk", (_GaitscopeWalkBase,), _members)
GaitscopeWalk = smhint.xml('<ShowInMenu category="gaitscope"/>')(GaitscopeWalk)
GaitscopeWalk = smproxy.source(name="GaitscopeWalk", label="Gaitscope Walk")(GaitscopeWalk)
# The groups follow the properties they name (ParaView resolves them in order).
_class = GaitscopeWalk._pv_original_func
_class._pvsm_proxy_xml = _class._pvsm_proxy_xml.replace(
    "</SourceProxy>", "".join(_groups()) + "</SourceProxy>", 1)
