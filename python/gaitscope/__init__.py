"""gaitscope: the kinematics of human walking ("Animating Human Walking", 2003) from Python.

A thin skin over gaitscope's C++ libraries, with the numbers of the command line to the bit:

    import gaitscope
    walk = gaitscope.simulate(overrides={"cycles": 2})   # gaitscope simulate --csv
    walk["theta_r_deg"], walk.joints                      # numpy arrays
    gaitscope.check()                                     # gaitscope check --json, as a dict
    gaitscope.atlas(sweeps=[("step_length", 0.4, 0.8, 50)])
    gaitscope.fit(overrides={"cycles": 2})                # (fitted configuration, report)
    gaitscope.render(view="dashboard")                    # (h, w, 3) uint8, needs X (Xvfb)
    gaitscope.keys()                                      # gaitscope keys --json

Every call that walks takes ``config`` (None: the defaults; a path to a JSON
configuration; or a dict) and ``overrides`` (a dict of dotted keys to values, as ``--set``
takes them: ``{"lean.c1": -20}``). A bad configuration raises ConfigError (a ValueError)
with the command line's message, naming the key and, for a typo, the nearest key. Long calls
release the GIL and stop on Ctrl-C with KeyboardInterrupt. Rendering (render, export) loads
VTK on first use only; the rest never does. See docs/python.md.
"""

import json
import warnings
from numbers import Real

from . import _core
from ._arguments import check_int, check_number, check_reference, config_input
from ._core import ConfigError, FitError, NormativeDataError, WalkError
from ._walk import Walk

__version__ = _core.version()
__all__ = ["keys", "simulate", "check", "normalised_cycle", "atlas", "fit", "render", "export", "Walk",
           "ConfigError", "FitError", "NormativeDataError", "WalkError"]


def keys():
    """The configuration keys: the list of dicts ``gaitscope keys --json`` prints (key,
    model, kind, unit, default, minimum, maximum, minimum_exclusive, maximum_exclusive,
    choices, meaning, allowed), in the key table's order. ``model`` is "every model" or the
    walking model that alone reads the key (the ``model`` key chooses it: seed or
    extended)."""
    return json.loads(_core.keys_json())


def simulate(config=None, overrides=None):
    """Runs the walk and returns a Walk: each column of ``gaitscope simulate --csv`` as a
    read-only numpy array (``walk["zeta_r_deg"]``), and ``walk.joints`` (frames, 13, 3).

    Raises ConfigError for a bad configuration and WalkError when a leg loses reach."""
    return Walk(_core.simulate(config_input(config, overrides)))


def _warn(warning):
    if warning:
        warnings.warn(warning, RuntimeWarning, stacklevel=3)


def check(config=None, overrides=None, reference=None, max_gps=None):
    """Validates the configuration, runs the walk and returns the dict ``gaitscope check
    --json`` prints: passed, completed, error, solver, direction, the walk's and each leg's
    metrics and ``realism`` (sagittal scores against the normative class ``reference``, or
    the class nearest the walk's speed). ``max_gps`` (degrees) makes the sagittal GPS part of
    ``passed``, as ``--max-gps``. A failing walk is a result (passed False), not an error."""
    reference = check_reference(reference)
    max_gps = check_number("max_gps", max_gps, minimum=0.0)
    text, warning = _core.check_json(config_input(config, overrides), reference, max_gps)
    _warn(warning)
    return json.loads(text)


def normalised_cycle(config=None, overrides=None, reference=None):
    """The walk's θ and ζ per side averaged over its strides on 0-100 % of the gait cycle,
    with the normative class's mean and SD (the curves of ``render --view chart
    --normative``): a dict of numpy arrays (cycle_percent, thigh_r_deg, thigh_l_deg,
    knee_r_deg, knee_l_deg, reference_thigh_mean_deg, reference_thigh_sd_deg,
    reference_knee_mean_deg, reference_knee_sd_deg) and numbers (reference_class, foot off
    per side, gps_sagittal_deg). NaN where the walk has no complete stride (walk 2 cycles or
    more)."""
    return _core.normalised_cycle(config_input(config, overrides), check_reference(reference))


def _sweep_text(sweep):
    if isinstance(sweep, str):
        return sweep
    if not isinstance(sweep, (tuple, list)) or len(sweep) != 4:
        raise TypeError(f"sweeps: each sweep is (key, minimum, maximum, count) or the text "
                        f"'KEY=MIN:MAX:COUNT', got {sweep!r}")
    key, low, high, count = sweep
    if not isinstance(key, str):
        raise TypeError(f"sweeps: the key of {sweep!r} must be a str")
    for name, bound in (("minimum", low), ("maximum", high)):
        if isinstance(bound, bool) or not isinstance(bound, Real):
            raise TypeError(f"sweeps: the {name} of {sweep!r} must be a number")
    check_int(f"sweeps: the count of {sweep!r}", count, 1, allow_none=False)
    return f"{key}={float(low)!r}:{float(high)!r}:{int(count)}"


def atlas(config=None, overrides=None, sweeps=(), threads=None, reference=None, max_gps=None):
    """Sweeps 1 to 3 numeric keys and checks every cell as ``gaitscope atlas`` does.

    ``sweeps``: (key, minimum, maximum, count) tuples (or 'KEY=MIN:MAX:COUNT' texts), the
    first varying fastest. Returns a dict of ``atlas.csv``'s column names to numpy arrays,
    one value per cell in the CSV's row order: the swept keys, ``feasible``, ``completed``,
    ``passed`` (bool), ``problem_key``, ``problem`` (str) and every number of check (NaN
    where the CSV is empty). ``threads``: None for every core. Raises ValueError for a bad
    sweep (the command line's message) and ConfigError for a bad base configuration."""
    import numpy as np
    if isinstance(sweeps, str) or (isinstance(sweeps, tuple) and len(sweeps) == 4
                                   and isinstance(sweeps[0], str) and "=" not in sweeps[0]):
        sweeps = [sweeps]  # one sweep given alone
    if not isinstance(sweeps, (list, tuple)):
        raise TypeError(f"sweeps: expected a list of (key, minimum, maximum, count), got "
                        f"{sweeps!r}")
    texts = [_sweep_text(sweep) for sweep in sweeps]
    threads = check_int("threads", threads, 1, 1024)
    reference = check_reference(reference)
    max_gps = check_number("max_gps", max_gps, minimum=0.0)
    names, swept, values, problem_keys, problems, _, warning = _core.atlas(
        config_input(config, overrides), texts, threads or 0, reference, max_gps)
    _warn(warning)
    out = {}
    axes = swept.shape[1]
    for i in range(axes):
        out[names[i]] = swept[:, i].copy()
    for i, name in enumerate(names[axes:]):
        column = values[:, i].copy()
        out[name] = column.astype(bool) if name in ("feasible", "completed", "passed") else column
        if name == "passed":
            out["problem_key"] = np.array(problem_keys, dtype=str)
            out["problem"] = np.array(problems, dtype=str)
    for column in out.values():
        column.flags.writeable = False
    return out


def fit(config=None, overrides=None, keys=None, reference=None, max_evaluations=20000):
    """Searches ``keys`` (a list of real-valued keys; None: the defaults of ``gaitscope
    fit``) for the walk closest to the normative data (lowest sagittal GPS) that still
    passes check, as ``gaitscope fit`` does. Returns (configuration, report): the fitted
    configuration as the dict ``fit --out`` writes, and a dict with the keys' values before
    and after, the realism scores before and after, the evaluations and the stages."""
    keys_text = None
    if keys is not None:
        if isinstance(keys, str) or not all(isinstance(k, str) for k in keys):
            raise TypeError(f"keys: expected a list of configuration keys (str), got {keys!r}")
        keys_text = ",".join(keys)
    reference = check_reference(reference)
    max_evaluations = check_int("max_evaluations", max_evaluations, 1, 2**31 - 1,
                                allow_none=False)
    configuration, report = _core.fit(config_input(config, overrides), keys_text, reference,
                                      max_evaluations)
    return json.loads(configuration), json.loads(report)


def _render_module():
    try:
        from . import _render  # VTK: loaded on first use only
    except ModuleNotFoundError:
        raise RuntimeError("gaitscope: render and export need a gaitscope built with VTK "
                             "(this one was built with -DGAITSCOPE_WITH_VTK=OFF)") from None
    return _render


def render(config=None, overrides=None, view="dashboard", frame=None, cycle_percent=None,
           size=(1280, 720), mode="full", normative=False, reference=None):
    """The picture ``gaitscope render`` writes, as an (height, width, 3) uint8 array.

    ``view``: dashboard, skeleton, chart, detj, workspace or map (the Movement Analysis
    Profile of the walk's realism analysis, as ``render --view map``); ``frame`` (an index) or
    ``cycle_percent`` (0-100 of the first cycle), by default the first frame with a singular
    knee; ``size`` (width, height); ``mode`` the skeleton's display mode; ``normative`` the
    chart's normative mode. Needs an X display (Xvfb). Loads VTK (first call only)."""
    if frame is not None and cycle_percent is not None:
        raise ValueError("frame and cycle_percent: give one or neither")
    frame = check_int("frame", frame, 0)
    cycle_percent = check_number("cycle_percent", cycle_percent)
    if cycle_percent is not None and not 0.0 <= cycle_percent <= 100.0:
        raise ValueError(f"cycle_percent: {cycle_percent!r}: allowed: a number from 0 to 100")
    if (not isinstance(size, (tuple, list)) or len(size) != 2):
        raise TypeError(f"size: expected (width, height), got {size!r}")
    width = check_int("size[0] (width)", size[0], 16, 8192, allow_none=False)
    height = check_int("size[1] (height)", size[1], 16, 8192, allow_none=False)
    for name, value in (("view", view), ("mode", mode)):
        if not isinstance(value, str):
            raise TypeError(f"{name}: expected a str, got {value!r}")
    reference = check_reference(reference)
    return _render_module().render(config_input(config, overrides), view, frame, cycle_percent,
                                   width, height, mode, bool(normative), reference)


def export(config=None, overrides=None, out=None, force=False, ascii=False, every=1,
           reference=None):
    """Writes the folder ``gaitscope export`` writes (gait.pvd, frames, det J field,
    angles.csv, gait.mot, ...) to ``out`` and returns its path. The folder appears whole or
    not at all (also on Ctrl-C). Loads VTK (first call only)."""
    import os
    if not isinstance(out, (str, os.PathLike)):
        raise TypeError(f"out: expected the folder to create (a path), got {out!r}")
    every = check_int("every", every, 1, allow_none=False)
    reference = check_reference(reference)
    folder, _, _, warning = _render_module().export(config_input(config, overrides),
                                                    os.fspath(out), bool(force), bool(ascii),
                                                    every, reference)
    _warn(warning)
    return folder
