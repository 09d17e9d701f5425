#!/usr/bin/python3
"""Heat maps of studies/examples/classifier_robustness.yaml: for every
classifier-robustness table in DIR one PNG beside it (raisc.figures.robustness:
a panel per method, rows design @ speed, columns road class, the fraction
of frames right in each cell). Prints, per table and method, the cells that
meet the issue's goals (>= 0.95 in A-C, >= 0.90 in D-E) and the lowest.
  /usr/bin/python3 scripts/plot_classifier_robustness.py results/classifier_robustness"""
import csv
import os
import sys

sys.path.insert(0, os.environ.get("RAISC_PYTHONPATH", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "python")))
from raisc import figures  # noqa: E402

GOAL = {"A": 0.95, "B": 0.95, "C": 0.95, "D": 0.90, "E": 0.90}


def goals(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for m in dict.fromkeys(r["method"] for r in rows):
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


d = sys.argv[1] if len(sys.argv) > 1 else "results/classifier_robustness"
tables = figures.robustness_tables(d)
if not tables:
    sys.exit(f"{d}: no classifier-robustness table")
for t in tables:
    goals(os.path.join(d, t))
for p in figures.write_pngs(d, out_dir=d, names={os.path.splitext(t)[0] for t in tables}, dpi=110):
    print("wrote", p)
