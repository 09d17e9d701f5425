#!/usr/bin/python3
"""Heat maps of studies/examples/classifier_robustness.yaml: for every
classifier-robustness table in DIR (a CSV with a fraction_right column) one
PNG beside it, one panel per method (pnn, iso_psd): rows design @ speed,
columns road class, the fraction of frames right in each cell (a failed run
is grey and marked 'failed'). Prints, per table and method, the cells that
meet the issue's goals (>= 0.95 in A-C, >= 0.90 in D-E) and the lowest.
  /usr/bin/python3 scripts/plot_classifier_robustness.py results/classifier_robustness"""
import csv
import glob
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

GOAL = {"A": 0.95, "B": 0.95, "C": 0.95, "D": 0.90, "E": 0.90}


def plot(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    methods = list(dict.fromkeys(r["method"] for r in rows))
    cells = list(dict.fromkeys((r["controller"], r["speed_kmh"]) for r in rows))
    classes = list(dict.fromkeys(r["road_class"] for r in rows))
    fig, axes = plt.subplots(1, len(methods), figsize=(4.2 * len(methods), 0.32 * len(cells) + 1.6), squeeze=False)
    for ax, m in zip(axes[0], methods):
        grid = np.full((len(cells), len(classes)), np.nan)
        lifted = np.zeros((len(cells), len(classes)), dtype=bool)
        for r in rows:
            if r["method"] != m or r["fraction_right"] == "":
                continue
            i, j = cells.index((r["controller"], r["speed_kmh"])), classes.index(r["road_class"])
            grid[i, j] = float(r["fraction_right"])
            lifted[i, j] = float(r["run_max_tire_load_ratio"]) >= 1
        cmap = plt.get_cmap("RdYlGn").copy()
        cmap.set_bad("0.7")
        ax.imshow(np.ma.masked_invalid(grid), cmap=cmap, vmin=0.5, vmax=1.0, aspect="auto")
        for i in range(len(cells)):
            for j in range(len(classes)):
                v = grid[i, j]
                ax.text(j, i, "failed" if np.isnan(v) else f"{100 * v:.0f}" + ("*" if lifted[i, j] else ""),
                        ha="center", va="center", fontsize=7)
        ax.set_xticks(range(len(classes)), classes)
        ax.set_yticks(range(len(cells)), [f"{c} @ {s} km/h" for c, s in cells], fontsize=7)
        ax.set_title(f"{m}: % of frames right\n(* the run's S_c >= 1)", fontsize=9)
        for only_contact in (False, True):
            met = {g: [0, 0] for g in ("A-C", "D-E")}
            low = {}
            for r in rows:
                if r["method"] != m:
                    continue
                if only_contact and (r["run_max_tire_load_ratio"] == "" or float(r["run_max_tire_load_ratio"]) >= 1):
                    continue
                g = "A-C" if r["road_class"] in "ABC" else "D-E"
                met[g][1] += 1
                v = float(r["fraction_right"]) if r["fraction_right"] else 0.0
                met[g][0] += v >= GOAL.get(r["road_class"], 0.9)
                if g not in low or v < low[g][0]:
                    low[g] = (v, f'{r["controller"]} {r["speed_kmh"]} km/h {r["road_class"]}')
            print(os.path.basename(path), m, "(runs with S_c < 1)" if only_contact else "(all cells)", "; ".join(
                f"{g}: {met[g][0]}/{met[g][1]} cells meet the goal, lowest {low[g][0]:.3f} ({low[g][1]})"
                for g in met if met[g][1]))
    ax.set_xlabel("road class")
    fig.tight_layout()
    out = os.path.splitext(path)[0] + ".png"
    fig.savefig(out, dpi=110)
    plt.close(fig)
    print("wrote", out)


def main(d):
    tables = [p for p in sorted(glob.glob(os.path.join(d, "*.csv")))
              if open(p).readline().startswith("method,controller,speed_kmh,road_class")]
    if not tables:
        sys.exit(f"{d}: no classifier-robustness table")
    for p in tables:
        plot(p)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "results/classifier_robustness")
