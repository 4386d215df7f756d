"""Shared fixtures of the Python module's tests: the gaitscope executable, the presets and
a runner that parses its output. CTest sets GAITSCOPE_EXE, GAITSCOPE_SOURCE_DIR and
PYTHONPATH=build/python (tests/python/CMakeLists.txt)."""

import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("GAITSCOPE_SOURCE_DIR",
                                     pathlib.Path(__file__).resolve().parents[2]))
EXE = os.environ.get("GAITSCOPE_EXE", str(SOURCE / "build" / "app" / "gaitscope"))
PRESETS = sorted((SOURCE / "data" / "presets").glob("*.json"))


def run_cli(*args, check_exit=(0,)):
    """Runs the executable; returns (stdout, stderr, exit code)."""
    result = subprocess.run([EXE, *map(str, args)], capture_output=True, text=True, timeout=600)
    assert result.returncode in check_exit, (args, result.returncode, result.stderr)
    return result.stdout, result.stderr, result.returncode


@pytest.fixture(params=PRESETS, ids=[p.stem for p in PRESETS])
def preset(request):
    return request.param
