#!/usr/bin/python3
"""Render the paper study's tables (results/paper/*.csv) as figures like the
paper's: PNG files in DIR/figures/. The figures are raisc.figures' (the
study report's, python/raisc/figures.py). Usage: scripts/plot_paper.py [DIR]"""
import os
import sys

sys.path.insert(0, os.environ.get("RAISC_PYTHONPATH", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "python")))
from raisc import figures  # noqa: E402

d = sys.argv[1] if len(sys.argv) > 1 else "results/paper"
paths = figures.write_pngs(d, names={name for name, *_ in figures.PAPER})
print(f"plot_paper: {len(paths)} figures in {os.path.join(d, 'figures')}")
