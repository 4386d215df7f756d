"""gaitscope.render gives the pixels `gaitscope render` writes; export writes the folder."""

import os

import matplotlib.image
import numpy as np
import pytest

import gaitscope
from conftest import run_cli

pytestmark = pytest.mark.skipif(not os.environ.get("DISPLAY"),
                                reason="rendering needs an X display: run under xvfb-run")


@pytest.mark.parametrize("view, args, kwargs", [
    ("skeleton", ["--frame", "40"], {"frame": 40}),
    ("dashboard", ["--cycle-percent", "30"], {"cycle_percent": 30}),
    ("chart", [], {}),
    ("map", [], {}),
    ("chart", ["--normative"], {"normative": True}),
])
def test_render_equals_the_png_of_the_command(tmp_path, view, args, kwargs):
    image = gaitscope.render(view=view, size=(320, 240), **kwargs)
    run_cli("render", "--view", view, *args, "--size", "320x240", "--out", tmp_path / "r.png")
    png = np.round(matplotlib.image.imread(tmp_path / "r.png")[:, :, :3] * 255).astype(np.uint8)
    assert image.dtype == np.uint8 and image.shape == (240, 320, 3)
    assert np.array_equal(image, png)


def test_render_arguments_are_checked():
    with pytest.raises(ValueError, match="view 'atlas'"):
        gaitscope.render(view="atlas")
    with pytest.raises(ValueError, match="view 'mapp'"):
        gaitscope.render(view="mapp")
    with pytest.raises(ValueError, match="normative=True"):
        gaitscope.render(view="map", normative=True)
    with pytest.raises(ValueError, match="frame and cycle_percent"):
        gaitscope.render(frame=1, cycle_percent=2)
    with pytest.raises(TypeError, match="size"):
        gaitscope.render(size=320)


def test_export_writes_the_folder(tmp_path):
    folder = gaitscope.export(overrides={"cycles": 1}, out=tmp_path / "walk")
    assert (tmp_path / "walk" / "gait.pvd").is_file() and folder.endswith("walk")
    with pytest.raises(ValueError, match="out"):
        gaitscope.export(overrides={"cycles": 1}, out=tmp_path / "walk")  # exists, no force
