"""Ctrl-C (SIGINT) stops every long call within a second with KeyboardInterrupt, and leaves no
file behind, neither in the working folder nor in the temporary folder (the atlas's records).
Each call runs in a child Python that is interrupted half a second into it."""

import os
import signal
import subprocess
import sys
import time

import pytest

CALLS = {
    "check": "gaitscope.check(overrides={'cycles': 1000000})",
    "atlas": "gaitscope.atlas(overrides={'cycles': 200}, sweeps=[('step_length', 0.3, 0.7, 400)], threads=2)",
    "fit": "gaitscope.fit(overrides={'cycles': 200}, max_evaluations=100000)",
    "simulate_threads": ("import threading\n"
                         "t = threading.Thread(target=lambda: gaitscope.check(overrides={'cycles': 1000000}), daemon=True)\n"
                         "t.start()\n"
                         "gaitscope.check(overrides={'cycles': 1000000})"),
}


def interrupt(code, cwd, tmpdir=None):
    script = ("import sys, time, gaitscope\n"
              "print('started', flush=True)\n"
              "try:\n" + "".join("    " + line + "\n" for line in code.splitlines()) +
              "    print('finished', flush=True)\n"
              "except KeyboardInterrupt:\n"
              "    print('interrupted', flush=True)\n")
    env = dict(os.environ, **({"TMPDIR": str(tmpdir)} if tmpdir else {}))
    child = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True,
                             cwd=cwd, env=env)
    assert child.stdout.readline().strip() == "started"
    time.sleep(0.5)
    sent = time.monotonic()
    child.send_signal(signal.SIGINT)
    out, _ = child.communicate(timeout=30)
    return out.strip(), time.monotonic() - sent


@pytest.mark.parametrize("name", CALLS)
def test_ctrl_c_stops_the_call_within_a_second(name, tmp_path_factory):
    cwd, tmpdir = tmp_path_factory.mktemp("cwd"), tmp_path_factory.mktemp("tmp")
    out, seconds = interrupt(CALLS[name], cwd, tmpdir)
    assert out == "interrupted"
    assert seconds < 1.0, f"{name}: {seconds:.2f} s from SIGINT to exit"
    assert list(cwd.iterdir()) == []
    assert list(tmpdir.iterdir()) == []


def test_ctrl_c_during_export_leaves_no_folder(tmp_path):
    out, seconds = interrupt(
        "gaitscope.export(overrides={'cycles': 2000}, out='walk_export')", tmp_path)
    assert out == "interrupted"
    assert seconds < 1.0
    assert list(tmp_path.iterdir()) == []
