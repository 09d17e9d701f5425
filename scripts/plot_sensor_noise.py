#!/usr/bin/python3
"""RMS body acceleration decrease against a swept sensor figure, from the
tables of studies/examples/sensor_noise.yaml (the stroke noise) or, with
--timing, studies/examples/sensor_timing.yaml (the transport delay and the
sensors' own rate): per design and swept value the decrease against the
passive car on the same road (eq 43), mean and 95 % CI (Student t) over the
roads; a failed run (a status other than ok) counts as missing. Writes
DIR/decrease.csv and DIR/decrease.png (with --timing, decrease_delay.* and
decrease_rate.*).
  /usr/bin/python3 scripts/plot_sensor_noise.py results/sensor_noise
  /usr/bin/python3 scripts/plot_sensor_noise.py results/sensor_timing --timing"""
import csv
import math
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from scipy import stats

# One plot per sweep: its passive stage, the designs' stages, the swept
# column, the x value of a swept 0 on the axis, and the axis.
NOISE = {"name": "decrease", "passive": "passive",
         "designs": ["hosm_direct", "hosm_kalman", "hosm_levant", "hosm_kalman_tuned", "skyhook_kalman"],
         "column": "sensors_stroke_noise", "key": "stroke_noise_m", "zero_at": 3e-6, "log": True,
         "xlabel": "stroke sensor noise, standard deviation [m] (leftmost point: 0)"}
DELAY = {"name": "decrease_delay", "passive": "passive_delay", "designs": ["hosm_delay", "skyhook_delay"],
         "column": "sensors_body_acc_delay_s", "key": "delay_s", "zero_at": 0.0, "log": False,
         "xlabel": "transport delay on every sensor [s] (the Kalman filter told of it)"}
RATE = {"name": "decrease_rate", "passive": "passive_rate", "designs": ["hosm_rate", "skyhook_rate"],
        "column": "sensors_body_acc_sample_rate_hz", "key": "sample_rate_hz", "zero_at": 5000.0, "log": True,
        "xlabel": "every sensor's own sample rate [Hz] (rightmost point: the controller's 5 kHz)"}


def rows(d, name):
    with open(os.path.join(d, name + ".csv"), newline="") as f:
        return list(csv.DictReader(f))


def plot(d, sweep):
    passive = {int(r["case"]): r for r in rows(d, sweep["passive"])}
    out = []
    for design in sweep["designs"]:
        by_noise = {}
        constraints = {}
        for r in rows(d, design):
            p = passive[int(r["case"])]
            n = float(r[sweep["column"]])
            by_noise.setdefault(n, [])
            constraints.setdefault(n, True)
            if r["status"] != "ok" or p["status"] != "ok":
                constraints[n] = False
                continue
            by_noise[n].append(100.0 * (1.0 - float(r["rms_body_acc_m_s2"]) / float(p["rms_body_acc_m_s2"])))
            constraints[n] = constraints[n] and r["constraints_ok"] == "true"
        for n in sorted(by_noise):
            v = by_noise[n]
            mean = sum(v) / len(v) if v else float("nan")
            ci = (stats.t.ppf(0.975, len(v) - 1) * math.sqrt(sum((x - mean) ** 2 for x in v) / (len(v) - 1) / len(v))
                  if len(v) > 1 else float("nan"))
            out.append({"design": design, sweep["key"]: n, "roads": len(v), "decrease_pct": mean,
                        "decrease_pct_ci95": ci, "constraints_ok": str(constraints[n]).lower()})
    table = os.path.join(d, sweep["name"] + ".csv")
    with open(table + ".tmp", "w", newline="") as f:  # renamed into place when complete
        w = csv.DictWriter(f, fieldnames=list(out[0]))
        w.writeheader()
        for r in out:
            w.writerow({k: ("" if isinstance(v, float) and math.isnan(v) else v) for k, v in r.items()})
    os.replace(table + ".tmp", table)
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for design in sweep["designs"]:
        sel = [r for r in out if r["design"] == design]
        x = [r[sweep["key"]] if r[sweep["key"]] != 0 else sweep["zero_at"] for r in sel]  # 0 drawn at its edge
        ax.errorbar(x, [r["decrease_pct"] for r in sel], yerr=[r["decrease_pct_ci95"] for r in sel], marker="o",
                    capsize=3, label=design)
    if sweep["log"]:
        ax.set_xscale("log")
    ax.set_yscale("symlog", linthresh=100)
    ax.axhline(0, color="k", lw=0.8)
    ax.set_xlabel(sweep["xlabel"])
    ax.set_ylabel("RMS body acceleration decrease vs passive [%]")
    ax.set_title("Class B, 40 km/h, realistic sensors: 5 roads per point, 95 % CI")
    ax.legend(fontsize=8)
    fig.tight_layout()
    png = os.path.join(d, sweep["name"] + ".png")
    fig.savefig(png + ".tmp.png", dpi=120)
    os.replace(png + ".tmp.png", png)


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if a != "--timing"]
    directory = args[0] if args else ("results/sensor_timing" if "--timing" in sys.argv else "results/sensor_noise")
    for s in ([DELAY, RATE] if "--timing" in sys.argv else [NOISE]):
        plot(directory, s)
