#!/usr/bin/python3
"""Pareto fronts of studies/pareto.yaml: for each objective pair (the front
stages front_<pair>_<design>.csv of DIR, their summaries beside them) one
PNG, one panel per road class, every design's front, the H2 reference front
(LQR with an ideal force actuator, closed form) and the passive car's point.
Prints per front its points and hypervolume (from the summaries, computed
by raisc) and the best first objective no worse than passive elsewhere.
  /usr/bin/python3 scripts/plot_pareto.py results/pareto"""
import csv
import glob
import os
import re
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

STYLE = {"hosm": ("tab:red", "o"), "skyhook": ("tab:blue", "s"), "lqr": ("tab:green", "^"),
         "ihosm": ("tab:purple", "D"), "ann": ("tab:orange", "v"), "h2": ("black", None)}


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def main(d):
    groups = {}
    for path in sorted(glob.glob(os.path.join(d, "front_*.csv"))):
        m = re.match(r"front_(.+)_([a-z0-9]+)\.csv$", os.path.basename(path))
        if not m or path.endswith(("_summary.csv", "_log.csv")):
            continue
        groups.setdefault(m.group(1), []).append((m.group(2), path))
    for pair, fronts in sorted(groups.items()):
        rows0 = read(fronts[0][1])
        objectives = [k for k in rows0[0].keys() if k not in ("controller", "road", "point")][:2] if rows0 else []
        summaries = {design: read(p.replace(".csv", "_summary.csv")) for design, p in fronts}
        roads = sorted({s["road"] for ss in summaries.values() for s in ss})
        fig, axes = plt.subplots(1, len(roads), figsize=(4.6 * len(roads), 4.0), squeeze=False)
        for ax, road in zip(axes[0], roads):
            passive = None
            for design, path in fronts:
                pts = [r for r in read(path) if r["road"] == road]
                pts.sort(key=lambda r: float(r[objectives[0]]))
                xs = [float(r[objectives[1]]) for r in pts]
                ys = [float(r[objectives[0]]) for r in pts]
                colour, marker = STYLE.get(design, ("grey", "x"))
                s = next(x for x in summaries[design] if x["road"] == road)
                label = "%s (HV %.3g)" % ("H2 reference, ideal actuator" if design == "h2" else design, float(s["hypervolume"] or "nan"))
                if design == "h2":
                    ax.plot(xs, ys, "-", color=colour, lw=1.2, label=label)
                else:
                    ax.plot(xs, ys, marker=marker, ls="-", lw=0.8, ms=3.5, color=colour, label=label)
                if design != "h2" and s["passive_" + objectives[0]]:
                    passive = (float(s["passive_" + objectives[1]]), float(s["passive_" + objectives[0]]))
                best = s["best_%s_no_worse_than_passive" % objectives[0]]
                print("%-8s %-8s %s: %3s points, hypervolume %s, best %s no worse than passive %s (%s %% below)" % (
                    pair, design, road, s["points"], s["hypervolume"], objectives[0], best or "none",
                    s["decrease_no_worse_than_passive_pct"] or "-"))
            if passive:
                ax.plot(*passive, "k*", ms=12, label="passive")
            ax.set_title("class %s" % road)
            ax.set_xlabel(objectives[1])
            ax.set_ylabel(objectives[0] + " [m/s^2]")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=6.5)
        fig.tight_layout()
        out = os.path.join(d, "pareto_%s.png" % pair)
        fig.savefig(out, dpi=110)
        print("wrote", out)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "results/pareto")
