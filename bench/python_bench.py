"""Timing benchmark of the Python module (run by scripts/bench; prints a table and writes JSON).

1. A frame delivered into numpy (gaitscope.simulate) against a C++ frame of the library's
   simulateWalk (all frames into a std::vector), the same walk, alternating, same process.
   Target: at most 1.3x.
2. An atlas from Python (gaitscope.atlas) against the command (gaitscope atlas --out, which
   also writes its files and starts a process). Target: as fast.
3. Two Python threads walking at once against one (target: well under 2x), next to the same
   for the library's simulateWalk called from two threads (the machine's own scaling).

Usage: PYTHONPATH=build/python /usr/bin/python3 bench/python_bench.py GAITSCOPE_EXE [OUT.json]
"""
import json
import os
import subprocess
import sys
import tempfile
import threading
import time

import gaitscope
from gaitscope import _core
from gaitscope._arguments import config_input

exe = sys.argv[1] if len(sys.argv) > 1 else "build/app/gaitscope"
out_path = sys.argv[2] if len(sys.argv) > 2 else None
results = {}

# 1. per frame, interleaved rounds of 20 walks of 50 cycles (5 401 frames); the median round
overrides = {"cycles": 50}
rounds, repeats = 15, 20
python_frame, cpp_frame = [], []
for _ in range(rounds):
    start = time.perf_counter()
    frames = 0
    for _ in range(repeats):
        frames += gaitscope.simulate(overrides=overrides).frames
    python_frame.append((time.perf_counter() - start) / frames)
    cpp_frame.append(_core.time_simulate_walk(config_input(None, overrides), repeats))
python_frame.sort()
cpp_frame.sort()
results["frame_into_numpy_ns"] = python_frame[rounds // 2] * 1e9
results["frame_cpp_simulateWalk_ns"] = cpp_frame[rounds // 2] * 1e9
results["frame_ratio"] = results["frame_into_numpy_ns"] / results["frame_cpp_simulateWalk_ns"]

# 2. atlas, 2 threads, 50 x 20 cells
sweeps = [("step_length", 0.3, 0.9, 50), ("lean.c2", -900, -100, 20)]
texts = ["step_length=0.3:0.9:50", "lean.c2=-900:-100:20"]
python_atlas, command_atlas = [], []
for _ in range(3):
    start = time.perf_counter()
    gaitscope.atlas(overrides={"cycles": 2}, sweeps=sweeps, threads=2)
    python_atlas.append(time.perf_counter() - start)
    with tempfile.TemporaryDirectory() as folder:
        args = [exe, "atlas", "--set", "cycles=2", "--threads", "2", "--quiet",
                "--out", os.path.join(folder, "a")]
        for text in texts:
            args += ["--sweep", text]
        start = time.perf_counter()
        subprocess.run(args, check=True)
        command_atlas.append(time.perf_counter() - start)
results["atlas_python_s"] = min(python_atlas)
results["atlas_command_s"] = min(command_atlas)
results["atlas_ratio"] = results["atlas_python_s"] / results["atlas_command_s"]

# 3. two threads: 40 walks of 50 cycles each, alone and two at once; the same with the library's
# simulateWalk alone (which needs no GIL at all), as the machine's own scaling in this run
small = {"cycles": 50}
def python_walks():
    for _ in range(40):
        gaitscope.simulate(overrides=small)
def cpp_walks():
    _core.time_simulate_walk(config_input(None, small), 40)
def timed(work, threads):
    pool = [threading.Thread(target=work) for _ in range(threads)]
    start = time.perf_counter()
    for t in pool:
        t.start()
    for t in pool:
        t.join()
    return time.perf_counter() - start
for name, work in (("python", python_walks), ("cpp", cpp_walks)):
    ones, twos = [], []
    for _ in range(5):
        ones.append(timed(work, 1))
        twos.append(timed(work, 2))
    results[f"{name}_one_thread_s"] = min(ones)
    results[f"{name}_two_threads_s"] = min(twos)
    results[f"{name}_two_threads_ratio"] = min(twos) / min(ones)

for name, value in results.items():
    print(f"{name:28s} {value:10.4g}")
if out_path:
    with open(out_path, "w") as handle:
        json.dump(results, handle, indent=2)
