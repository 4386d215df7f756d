"""gaitscope.simulate against `gaitscope simulate --csv -`, bit for bit, for every preset."""

import csv
import io

import numpy as np
import pytest

import gaitscope
from conftest import run_cli


def cli_walk(*args):
    out, _, _ = run_cli("simulate", *args, "--csv", "-")
    rows = list(csv.reader(io.StringIO(out)))
    return rows[0], rows[1:]


def assert_same_as_csv(walk, header, rows):
    assert list(walk.columns) == header
    assert walk.frames == len(rows)
    for index, name in enumerate(header):
        text = [row[index] for row in rows]
        column = walk[name]
        if name.startswith("branch_"):
            assert list(column) == text, name
        elif column.dtype == np.int64:
            assert np.array_equal(column, np.array([int(t) for t in text])), name
        else:
            # float() reads the shortest round-trip text back to the very same double.
            expected = np.array([float(t) for t in text])
            assert np.array_equal(column.view(np.uint64), expected.view(np.uint64)), name


def test_every_preset_matches_the_csv_to_the_bit(preset):
    try:
        walk = gaitscope.simulate(preset)
    except gaitscope.ConfigError as error:
        # An infeasible preset: the command line refuses it with the same message.
        _, err, code = run_cli("simulate", preset, "--csv", "-", check_exit=(2,))
        assert err.strip() == "gaitscope: " + str(error)
        return
    except gaitscope.WalkError as error:
        # A leg loses reach mid-walk: the command line stops there too (exit 3), same reason.
        _, err, _ = run_cli("simulate", preset, "--csv", "-", check_exit=(3,))
        reason = str(error).split(". Try")[0]
        assert reason.startswith("the walk stopped: ") and reason in err
        assert isinstance(error, RuntimeError)
        return
    header, rows = cli_walk(preset)
    assert_same_as_csv(walk, header, rows)


def test_defaults_dict_and_overrides_match_the_csv():
    walk = gaitscope.simulate({"cycles": 2, "step_length": 0.55},
                              overrides={"lean.c1": -20, "direction": "left"})
    header, rows = cli_walk("--set", "cycles=2", "--set", "step_length=0.55", "--set",
                            "lean.c1=-20", "--set", "direction=left")
    assert_same_as_csv(walk, header, rows)


def test_columns_are_read_only_views_without_a_copy():
    walk = gaitscope.simulate()
    theta = walk["theta_r_deg"]
    assert np.shares_memory(theta, walk.block)
    assert np.shares_memory(walk.joints, walk.block)
    with pytest.raises(ValueError):
        theta[0] = 1.0
    with pytest.raises(ValueError):
        walk.joints[0, 0, 0] = 1.0
    assert walk.joints.shape == (walk.frames, 13, 3)
    # joints[:, j] is the CSV's <joint>_x, _y, _z
    for j, name in enumerate(walk.joint_names):
        for axis, suffix in enumerate("xyz"):
            assert np.array_equal(walk.joints[:, j, axis], walk[f"{name}_{suffix}"])
    assert walk["frame"].dtype == np.int64 and list(walk["frame"][:3]) == [0, 1, 2]
    assert set(walk["branch_r"]) <= {"regular", "singular"}
    assert len(walk) == len(walk.columns) and "zeta_l_deg" in walk


def test_a_typo_raises_config_error_with_the_suggestion():
    with pytest.raises(gaitscope.ConfigError, match='did you mean "lean.c1"') as info:
        gaitscope.simulate(overrides={"lean.c11": 3})
    assert isinstance(info.value, ValueError)
    _, err, _ = run_cli("simulate", "--set", "lean.c11=3", "--csv", "-", check_exit=(2,))
    # The command line's message, naming the override as the caller wrote it.
    assert str(info.value).startswith("overrides lean.c11=3: ")
    assert err.strip() == "gaitscope: " + str(info.value).replace("overrides", "--set", 1)


def test_an_out_of_range_value_names_the_key_and_the_range():
    with pytest.raises(gaitscope.ConfigError, match="step_length") as info:
        gaitscope.simulate(overrides={"step_length": -1})
    _, err, _ = run_cli("simulate", "--set", "step_length=-1", "--csv", "-", check_exit=(2,))
    assert err.strip() == "gaitscope: " + str(info.value)


def test_a_missing_file_is_a_config_error(tmp_path):
    with pytest.raises(gaitscope.ConfigError, match="nothing.json"):
        gaitscope.simulate(tmp_path / "nothing.json")


@pytest.mark.parametrize("config, overrides, message", [
    (3, None, "config: expected None"),
    (None, ["cycles=2"], "overrides: expected a dict"),
    (None, {"cycles": True}, r"overrides\['cycles'\]: expected a number"),
    (None, {1: 2}, "overrides: keys are dotted"),
])
def test_argument_types_are_checked(config, overrides, message):
    with pytest.raises(TypeError, match=message):
        gaitscope.simulate(config, overrides)


def test_an_unknown_column_lists_the_columns():
    with pytest.raises(KeyError, match="theta_r_deg"):
        gaitscope.simulate()["theta"]
