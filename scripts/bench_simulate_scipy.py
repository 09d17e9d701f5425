#!/usr/bin/python3
"""raisc simulate against SciPy's solve_ivp on the same passive car (issue 18).

    scripts/bench_simulate_scipy.py [--raisc build/raisc] [--duration 200] [--scipy-duration 20]

Times `raisc simulate --road C --controller passive --duration D` (the whole
process: road synthesis, the loop, the metrics file) and a solve_ivp (RK45,
rtol 1e-6, atol 1e-9) integration of the same quarter car (eqs 1-2, no
actuator) on the same road: raisc's own road, read from its trace (x_f at
every step, decimation 1) and interpolated by a cubic spline. The car's
parameters are read from `raisc keys` (one home). Prints simulated seconds
per wall second for each and their ratio, and both RMS body accelerations
over the same window (a check that the two integrate the same car).
"""
import argparse
import csv
import os
import re
import subprocess
import sys
import tempfile
import time

import numpy as np
from scipy.integrate import solve_ivp
from scipy.interpolate import CubicSpline


def vehicle_defaults(raisc):
    out = subprocess.run([raisc, "keys"], check=True, capture_output=True, text=True).stdout
    v = {}
    for line in out.splitlines():
        m = re.match(r"vehicle\.(\w+)\s+\[number[^\]]*\]\s+default\s+(\S+)", line)
        if m:
            v[m.group(1)] = float(m.group(2))
    return v


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--raisc", default=os.path.join(os.path.dirname(__file__), "..", "build", "raisc"))
    ap.add_argument("--duration", type=float, default=200.0, help="raisc's simulated time [s]")
    ap.add_argument("--scipy-duration", type=float, default=20.0, help="SciPy's simulated time [s]")
    a = ap.parse_args()
    v = vehicle_defaults(a.raisc)
    with tempfile.TemporaryDirectory() as tmp:
        metrics = os.path.join(tmp, "m.csv")
        t0 = time.perf_counter()
        subprocess.run([a.raisc, "simulate", "--road", "C", "--controller", "passive", "--duration", str(a.duration),
                        "--metrics", metrics], check=True)
        wall_raisc = time.perf_counter() - t0
        # The same road (and raisc's states, for the check), every step.
        trace = os.path.join(tmp, "t.csv")
        subprocess.run([a.raisc, "simulate", "--road", "C", "--controller", "passive", "--duration",
                        str(a.scipy_duration), "--trace", trace, "--set", "simulation.trace_decimation=1",
                        "--set", "simulation.settle_time=0", "--metrics", os.path.join(tmp, "m2.csv")], check=True)
        with open(trace) as f:
            rows = list(csv.DictReader(f))
    t = np.array([float(r["t_s"]) for r in rows])
    xf = np.array([float(r["road_m"]) for r in rows])
    acc_raisc = np.array([float(r["body_acc_m_s2"]) for r in rows])
    road = CubicSpline(t, xf)
    mb, mw, kt, ks, kn, cp = (v[k] for k in ("sprung_mass", "unsprung_mass", "tire_stiffness", "spring_stiffness",
                                             "spring_cubic", "damping"))

    def rhs(_t, y):
        xb, vb, xw, vw = y
        d = xb - xw
        fs = ks * d + kn * d ** 3 + cp * (vb - vw)
        return [vb, -fs / mb, vw, (fs - kt * (xw - road(_t))) / mw]

    y0 = [xf[0], 0.0, xf[0], 0.0]
    t0 = time.perf_counter()
    sol = solve_ivp(rhs, (t[0], t[-1]), y0, method="RK45", rtol=1e-6, atol=1e-9, t_eval=t)
    wall_scipy = time.perf_counter() - t0
    if not sol.success:
        sys.exit("solve_ivp failed: " + sol.message)
    xb, vb, xw, vw = sol.y
    d = xb - xw
    acc_scipy = -(ks * d + kn * d ** 3 + cp * (vb - vw)) / mb
    rate_raisc = a.duration / wall_raisc
    rate_scipy = (t[-1] - t[0]) / wall_scipy
    print(f"raisc simulate --road C --controller passive --duration {a.duration:g}: {wall_raisc:.3f} s wall, "
          f"{rate_raisc:.0f} simulated s per wall s")
    print(f"scipy solve_ivp RK45 rtol 1e-6 on the same car and road ({t[-1]:g} s): {wall_scipy:.3f} s wall, "
          f"{rate_scipy:.2f} simulated s per wall s")
    print(f"ratio: {rate_raisc / rate_scipy:.0f}x")
    print(f"RMS body acceleration over the same {t[-1]:g} s: raisc {np.sqrt(np.mean(acc_raisc ** 2)):.5f}, "
          f"scipy {np.sqrt(np.mean(acc_scipy ** 2)):.5f} m/s^2")


if __name__ == "__main__":
    main()
