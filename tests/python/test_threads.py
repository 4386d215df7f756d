"""The long calls release the GIL: while one thread walks, Python code runs in another, and
two walking threads give the same numbers as one."""

import threading
import time

import numpy as np
import pytest

import gaitscope

CALLS = {
    "simulate": lambda: gaitscope.simulate(overrides={"cycles": 3000}),
    "check": lambda: gaitscope.check(overrides={"cycles": 3000}),
    "atlas": lambda: gaitscope.atlas(sweeps=[("step_length", 0.4, 0.8, 600)], threads=1),
}


@pytest.mark.parametrize("name", CALLS)
def test_python_runs_while_a_call_walks(name):
    done = threading.Event()
    worker = threading.Thread(target=lambda: (CALLS[name](), done.set()))
    began = time.perf_counter()
    worker.start()
    ticks = 0
    while not done.is_set():  # pure Python: runs only while the walk does not hold the GIL
        ticks += 1
    worker.join()
    seconds = time.perf_counter() - began
    assert seconds > 0.05, "the call is too short to tell"
    # Holding the GIL, the walk would stop this loop for the whole call (ticks stays tiny).
    assert ticks > 20000 * seconds, (ticks, seconds)


def test_two_threads_walk_the_same_numbers():
    results = [None, None]

    def walk(i):
        results[i] = gaitscope.simulate(overrides={"cycles": 200, "lean.c2": -500 - i})

    threads = [threading.Thread(target=walk, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for i in range(2):
        alone = gaitscope.simulate(overrides={"cycles": 200, "lean.c2": -500 - i})
        assert np.array_equal(results[i].block, alone.block)
