"""The walking models from Python: the `model` key as an override (the extended model walks,
checks and fits as on the command line, with its stance columns), and a bad model word."""

import json

import numpy as np
import pytest

import gaitscope
from conftest import run_cli
from test_simulate import assert_same_as_csv, cli_walk

EXTENDED = {"model": "extended", "cycles": 2}
SETS = ["--set", "model=extended", "--set", "cycles=2"]


def test_keys_name_each_keys_model():
    keys = {key["key"]: key for key in gaitscope.keys()}
    out, _, _ = run_cli("keys", "--json")
    assert [key["model"] for key in keys.values()] == [key["model"] for key in json.loads(out)]
    assert keys["step_length"]["model"] == "every model"
    extended = [name for name, key in keys.items() if key["model"] == "extended"]
    assert extended and all(name.startswith("extended.") for name in extended)
    assert keys["model"]["choices"] == ["seed", "extended"]


def test_the_extended_model_walks_with_its_stance_columns_at_the_csvs_end():
    walk = gaitscope.simulate(overrides=EXTENDED)
    header, rows = cli_walk(*SETS)
    assert_same_as_csv(walk, header, rows)  # every column, its order and its bits
    assert walk.columns[-2:] == ("stance_r", "stance_l")
    seed = gaitscope.simulate(overrides={"cycles": 2})
    assert not np.array_equal(seed["zeta_r_deg"][:50], walk["zeta_r_deg"][:50])
    # The stance flags follow the frames: a planted foot stands on the ground and does not
    # move from one planted frame to the next; the extended model has double support.
    for side in "rl":
        stance = walk[f"stance_{side}"].astype(bool)
        assert set(np.unique(walk[f"stance_{side}"])) == {0, 1}
        foot = walk.joints[:, walk.joint_names.index(f"foot_{side}")]
        assert np.abs(foot[stance, 1]).max() < 1e-6
        held = stance[1:] & stance[:-1]
        assert held.any()
        assert np.abs(np.diff(foot[:, 0])[held]).max() < 1e-6
    both = walk["stance_r"].astype(bool) & walk["stance_l"].astype(bool)
    assert both.any() and not both.all()


def test_check_and_fit_follow_the_model():
    assert gaitscope.check(overrides=EXTENDED) == json.loads(run_cli("check", *SETS,
                                                                     "--json")[0])
    configuration, report = gaitscope.fit(overrides=EXTENDED, max_evaluations=3)
    assert configuration["model"] == "extended"
    # The extended model's default keys, as `gaitscope fit` searches them: keys it reads,
    # its own among them.
    model_of = {key["key"]: key["model"] for key in gaitscope.keys()}
    assert report["keys"]
    assert all(model_of[key] in ("every model", "extended") for key in report["keys"])
    assert any(model_of[key] == "extended" for key in report["keys"])
    # A key the model does not read is refused, with the command line's message.
    with pytest.raises(gaitscope.FitError, match="has no effect on a walk of model") as error:
        gaitscope.fit(overrides=EXTENDED, keys=["lean.c2"], max_evaluations=3)
    _, err, _ = run_cli("fit", *SETS, "--keys", "lean.c2", "--out", "-", check_exit=(2,))
    # The command line names its flag, --keys, where Python names the argument, keys.
    assert err.splitlines()[0] == "gaitscope: --" + str(error.value)


def test_an_override_the_model_does_not_read_warns_as_the_command_line():
    with pytest.warns(RuntimeWarning, match="has no effect") as record:
        gaitscope.simulate(overrides={"cycles": 1, "extended.strike_knee_deg": 8.0})
    _, err, _ = run_cli("simulate", "--set", "cycles=1", "--set", "extended.strike_knee_deg=8",
                        "--csv", "-")
    assert str(record[0].message).replace("overrides", "--set", 1)in err


@pytest.mark.parametrize("call", [gaitscope.simulate, gaitscope.check])
def test_a_bad_model_word_raises_with_the_allowed_words(call):
    with pytest.raises(gaitscope.ConfigError) as error:
        call(overrides={"model": "walker"})
    message = str(error.value)
    assert '"model"' in message and '"walker"' in message
    assert '"seed"' in message and '"extended"' in message
    _, err, _ = run_cli("simulate", "--set", "model=walker", "--csv", "-", check_exit=(2,))
    assert err.strip() == "gaitscope: " + message.replace("overrides", "--set", 1)
