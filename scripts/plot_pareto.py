#!/usr/bin/python3
"""Pareto fronts of studies/pareto.yaml: for each objective pair one PNG
DIR/pareto_<pair>.png (raisc.figures.pareto: a panel per road class, every
design's front, the H2 reference front and the passive car's point), and per
front its points and hypervolume from the summaries raisc wrote.
  /usr/bin/python3 scripts/plot_pareto.py results/pareto"""
import csv
import os
import sys

sys.path.insert(0, os.environ.get("RAISC_PYTHONPATH", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "python")))
from raisc import figures  # noqa: E402

d = sys.argv[1] if len(sys.argv) > 1 else "results/pareto"
for pair, fronts in sorted(figures._front_groups(d).items()):
    for design, path in fronts:
        with open(path.replace(".csv", "_summary.csv"), newline="") as f:
            for s in csv.DictReader(f):
                first = next(k[len("best_"):-len("_no_worse_than_passive")] for k in s if k.startswith("best_"))
                print("%-8s %-8s %s: %3s points, hypervolume %s, best %s no worse than passive %s (%s %% below)" % (
                    pair, design, s["road"], s["points"], s["hypervolume"], first,
                    s["best_%s_no_worse_than_passive" % first] or "none", s["decrease_no_worse_than_passive_pct"] or "-"))
for p in figures.write_pngs(d, out_dir=d, names={f"pareto_{pair}" for pair in figures._front_groups(d)}, dpi=110):
    print("wrote", p)
