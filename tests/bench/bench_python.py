#!/usr/bin/env python3
"""What a Python call costs beyond the run (issue: at most 5 % on a 10 s run).

The same configuration (HOSM-NSTSM with the paper's C_B gains, class B, 40
km/h, a 10 s run) timed as ``raisc.simulate`` from Python (configuration
from a dict of --set keys, the GIL released, the Run built) and as the run
alone in C++ (``simulate_run`` in a loop inside the module), interleaved,
the fastest of N each; also ``simulate_many`` of 16 such runs against a
Python loop of ``simulate`` on the same configurations.

    PYTHONPATH=build/python /usr/bin/python3 tests/bench/bench_python.py [N]
"""
import platform
import sys
import time

import raisc
from raisc import _raisc

N = 15
SET = {"controller.type": "hosm", "controller.kappa1": 440, "controller.kappa2": 512, "controller.beta1": 39,
       "controller.beta2": 7.8, "road.class": "B", "simulation.duration": 10.0}


def cpu():
    try:
        with open("/proc/cpuinfo") as f:
            return next(l.split(":", 1)[1].strip() for l in f if l.startswith("model name"))
    except (OSError, StopIteration):
        return platform.processor()


def overhead(n=N):
    py, cpp = [], []
    for _ in range(n):
        t0 = time.perf_counter()
        raisc.simulate(set=SET)
        py.append(time.perf_counter() - t0)
        cpp.extend(_raisc._time_simulate_cpp(None, SET, 1))
    return min(py), min(cpp)


def many(threads=2, runs=16):
    configs = [raisc.Config(set=dict(SET, **{"simulation.seed": s})) for s in range(runs)]
    t0 = time.perf_counter()
    for c in configs:
        raisc.simulate(c)
    loop = time.perf_counter() - t0
    t0 = time.perf_counter()
    raisc.simulate_many(configs, threads=threads)
    return loop, time.perf_counter() - t0


if __name__ == "__main__":
    N = int(sys.argv[1]) if len(sys.argv) > 1 else N
    py, cpp = overhead(N)
    print(f"CPU: {cpu()}; raisc {raisc.__version__} ({raisc.git_commit}), {_raisc._lane_count()} lanes a group")
    print(f"a 10 s run: Python call {py * 1e3:.3f} ms, C++ alone {cpp * 1e3:.3f} ms: "
          f"{100 * (py / cpp - 1):+.2f} % (fastest of {N} each, interleaved)")
    loop, m = many()
    print(f"16 such runs: a Python loop {loop:.3f} s, simulate_many on 2 threads {m:.3f} s: {loop / m:.2f}x")
