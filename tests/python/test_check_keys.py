"""gaitscope.check and gaitscope.keys against `check --json` and `keys --json`; the walking
part of the module never loads VTK."""

import json
import os
import subprocess
import sys

import pytest

import gaitscope
from conftest import run_cli


def test_keys_equal_keys_json():
    out, _, _ = run_cli("keys", "--json")
    assert gaitscope.keys() == json.loads(out)


def test_every_preset_checks_as_the_command_line(preset):
    try:
        result = gaitscope.check(preset)
    except gaitscope.ConfigError as error:
        _, err, _ = run_cli("check", preset, "--json", check_exit=(2,))
        assert err.strip() == "gaitscope: " + str(error)
        return
    out, _, code = run_cli("check", preset, "--json", check_exit=(0, 1))
    assert result == json.loads(out)
    assert result["passed"] == (code == 0)


@pytest.mark.parametrize("args, kwargs", [
    (["--reference", "slow"], {"reference": "slow"}),
    (["--max-gps", "5"], {"max_gps": 5}),
    (["--set", "cycles=3", "--set", "step_length=0.55", "--set", "lean.c2=-400"],
     {"overrides": {"cycles": 3, "step_length": 0.55, "lean.c2": -400}}),
])
def test_check_options_as_the_flags(args, kwargs):
    out, _, _ = run_cli("check", "--json", *args, check_exit=(0, 1))
    assert gaitscope.check(**kwargs) == json.loads(out)


def test_unknown_reference_class_is_a_value_error():
    with pytest.raises(ValueError, match="reference 'walking'.*slow"):
        gaitscope.check(reference="walking")
    with pytest.raises(TypeError, match="reference: expected"):
        gaitscope.check(reference=3)
    with pytest.raises(ValueError, match="max_gps"):
        gaitscope.check(max_gps=-1)


def test_walking_never_loads_vtk():
    code = ("import gaitscope\n"
            "gaitscope.simulate(); gaitscope.check(); gaitscope.keys()\n"
            "gaitscope.atlas(sweeps=[('step_length', 0.4, 0.8, 3)], threads=1)\n"
            "maps = open('/proc/self/maps').read()\n"
            "print('libvtk' in maps, 'libgaitscope' in maps or '_core' in maps)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         env=os.environ, check=True).stdout
    assert out.split() == ["False", "True"]
