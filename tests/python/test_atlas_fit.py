"""gaitscope.atlas against the command's atlas.csv, gaitscope.fit against `gaitscope fit`."""

import csv
import json
import math

import numpy as np
import pytest

import gaitscope
from conftest import PRESETS, run_cli

SWEEPS = [("step_length", 0.3, 0.9, 7), ("lean.c2", -600, 0, 4)]


def read_atlas_csv(folder):
    with open(folder / "atlas.csv", newline="") as handle:
        rows = list(csv.reader(handle))
    return rows[0], rows[1:]


@pytest.mark.parametrize("preset", [p for p in PRESETS if p.stem in ("stroll", "paper-reproduction")],
                         ids=lambda p: p.stem)
def test_atlas_matches_atlas_csv(tmp_path, preset):
    result = gaitscope.atlas(preset, sweeps=SWEEPS, threads=2)
    run_cli("atlas", preset, "--sweep", "step_length=0.3:0.9:7", "--sweep", "lean.c2=-600:0:4",
            "--out", tmp_path / "a", "--quiet", "--threads", "2")
    header, rows = read_atlas_csv(tmp_path / "a")
    assert list(result) == header
    assert all(len(column) == len(rows) == 28 for column in result.values())
    for index, name in enumerate(header):
        text = [row[index] for row in rows]
        column = result[name]
        if column.dtype == bool:
            assert list(column) == [t == "1" for t in text], name
        elif column.dtype.kind == "U":
            assert list(column) == text, name
        else:
            expected = np.array([float(t) if t else math.nan for t in text])
            same = (column.view(np.uint64) == expected.view(np.uint64)) | (
                np.isnan(column) & np.isnan(expected))
            assert same.all(), name
    assert result["feasible"].any() and not result["feasible"].all()


def test_a_swept_key_that_check_also_reports_keeps_both_columns():
    # cycles is a key and one of check's numbers: the dict, like atlas.csv, has both.
    result = gaitscope.atlas(sweeps=[("cycles", 1, 2, 2), ("step_length", 0.5, 0.6, 2)],
                             threads=1)
    one_axis = gaitscope.atlas(sweeps=[("step_length", 0.5, 0.6, 2)], threads=1)
    assert len(result) == len(one_axis) + 1
    assert list(result)[:2] == ["cycles", "step_length"]
    assert list(result["cycles"]) == [1, 2, 1, 2]
    assert list(result["check.cycles"]) == [1, 2, 1, 2]  # every cell completes


def test_atlas_refuses_a_sweep_of_a_key_the_model_does_not_read():
    with pytest.raises(ValueError, match="belongs to the extended model"):
        gaitscope.atlas(sweeps=[("extended.loading_knee_deg", 23, 24, 3)])
    result = gaitscope.atlas(overrides={"model": "extended"},
                             sweeps=[("extended.loading_knee_deg", 23, 24, 2)], threads=1)
    assert list(result["extended.loading_knee_deg"]) == [23, 24]


def test_atlas_leaves_no_records_behind(tmp_path, monkeypatch):
    # The cells go through record files as the command's do, in a temporary folder that the
    # call removes.
    monkeypatch.setenv("TMPDIR", str(tmp_path))
    result = gaitscope.atlas(sweeps=[("step_length", 0.4, 0.8, 5)], threads=2)
    assert len(result["feasible"]) == 5
    assert list(tmp_path.iterdir()) == []


def test_atlas_usage_errors_are_value_errors():
    with pytest.raises(ValueError, match="step_lenght"):
        gaitscope.atlas(sweeps=[("step_lenght", 0.4, 0.8, 5)])
    with pytest.raises(ValueError, match="MIN > MAX|minimum|greater"):
        gaitscope.atlas(sweeps=[("step_length", 0.8, 0.4, 5)])
    with pytest.raises(ValueError):
        gaitscope.atlas(sweeps=[])
    with pytest.raises(TypeError, match="sweeps"):
        gaitscope.atlas(sweeps=[("step_length", 0.4)])
    with pytest.raises(ValueError, match="threads"):
        gaitscope.atlas(sweeps=[("step_length", 0.4, 0.8, 5)], threads=0)


def test_fit_matches_the_command(tmp_path):
    config, report = gaitscope.fit(overrides={"cycles": 2}, keys=["step_length", "lean.c1"],
                                   max_evaluations=40)
    run_cli("fit", "--set", "cycles=2", "--keys", "step_length,lean.c1", "--max-evaluations",
            "40", "--out", tmp_path / "fitted.json")
    assert config == json.loads((tmp_path / "fitted.json").read_text())
    assert report["evaluations"] <= 40 and report["keys"] == ["step_length", "lean.c1"]
    assert report["realism_after"]["gps_sagittal_deg"] <= report["realism_before"]["gps_sagittal_deg"]
    # the fitted configuration walks and passes check
    assert gaitscope.check(config)["passed"]


def test_fit_errors():
    with pytest.raises(gaitscope.FitError, match="lean.c9"):
        gaitscope.fit(keys=["lean.c9"])
    with pytest.raises(ValueError, match="max_evaluations"):
        gaitscope.fit(max_evaluations=0)
