"""The examples in python/examples/ run headless (MPLBACKEND=Agg) and draw real pictures."""

import os
import pathlib
import subprocess
import sys

import matplotlib.image
import numpy as np
import pytest

from conftest import SOURCE

OUT = pathlib.Path(os.environ.get("GAITSCOPE_PYTHON_OUT", "out"))


@pytest.mark.parametrize("example", ["theta_zeta_normative", "atlas_heat_map"])
def test_example_draws_its_picture(example):
    OUT.mkdir(parents=True, exist_ok=True)
    png = OUT / f"{example}.png"
    png.unlink(missing_ok=True)
    subprocess.run([sys.executable, str(SOURCE / "python" / "examples" / f"{example}.py"),
                    str(png)], check=True, env=dict(os.environ, MPLBACKEND="Agg"), timeout=300)
    pixels = matplotlib.image.imread(png)[:, :, :3]
    assert pixels.shape[0] >= 300 and pixels.shape[1] >= 500
    # Coloured curves or cells, not an empty canvas: many pixels far from grey.
    saturation = pixels.max(axis=2) - pixels.min(axis=2)
    assert (saturation > 0.3).mean() > 0.004
