"""The ParaView plugin in pvbatch (headless, Xvfb): load it, set keys, read the time steps and
points, take a screenshot and look at its pixels. Skipped, saying why, without ParaView."""

import json
import os
import pathlib
import shutil
import subprocess

import numpy as np
import pytest

import gaitscope
from conftest import SOURCE

BUILD = pathlib.Path(os.environ.get("PYTHONPATH", "build/python").split(":")[0]).parent
OUT = pathlib.Path(os.environ.get("GAITSCOPE_PYTHON_OUT", BUILD / "tests" / "python" / "out"))


def test_plugin_walks_in_pvbatch():
    if not shutil.which("pvbatch"):
        pytest.skip("ParaView's pvbatch is not installed (apt-get install paraview)")
    if not os.environ.get("DISPLAY"):
        pytest.skip("no X display: run under xvfb-run (pvbatch renders)")
    OUT.mkdir(parents=True, exist_ok=True)
    shot = OUT / "paraview_gaitscope_walk.png"
    env = dict(os.environ, GAITSCOPE_BUILD_DIR=str(BUILD))
    run = subprocess.run([str(SOURCE / "scripts" / "paraview-gaitscope"), "--pvbatch",
                          str(SOURCE / "tests" / "python" / "paraview_script.py"),
                          str(BUILD / "python" / "plugins" / "gaitscope_paraview.py"), str(shot)],
                         capture_output=True, text=True, env=env, timeout=300)
    lines = [l for l in run.stdout.splitlines() if l.startswith("RESULT ")]
    assert run.returncode == 0 and lines, run.stdout + run.stderr
    result = json.loads(lines[0][len("RESULT "):])
    expected = gaitscope.simulate(overrides={"cycles": 2, "step_length": 0.55})
    assert result["autoloaded"]  # by scripts/paraview-gaitscope (PV_PLUGIN_PATH + getargspec)
    assert result["steps"] == expected.frames
    assert result["points"] == 13
    assert result["field_points"] > 1000 and "detJ" in result["field_arrays"]
    # The infeasible walk: no data, and the command line's message in the output window.
    assert result["infeasible_points"] == 0
    with pytest.raises(gaitscope.ConfigError) as error:
        gaitscope.simulate(overrides={"cycles": 2, "step_length": 5.0})
    assert str(error.value).splitlines()[0] in run.stderr
    import matplotlib.image
    pixels = (matplotlib.image.imread(shot)[:, :, :3] * 255).astype(np.uint8)
    assert pixels.shape == (480, 640, 3)
    red = (pixels[:, :, 0] > 150) & (pixels[:, :, 1] < 100) & (pixels[:, :, 2] < 100)
    background = (pixels == pixels[0, 0]).all(axis=2)
    assert 200 < red.sum() < 0.2 * red.size, red.sum()  # the skeleton's bones, drawn
    assert background.sum() > 0.7 * background.size  # the view's background around it
