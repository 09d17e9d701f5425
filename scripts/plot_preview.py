#!/usr/bin/python3
"""The road-preview study's table and figure, from the tables of
studies/preview.yaml (raisc.figures.preview_table): the preview LQ's RMS body
acceleration decrease against the passive car on the same roads (mean and
95 % CI) against the horizon and against the previewed height's noise, beside
the exact preview LQ's bound and the design's own front at each horizon.
Writes DIR/preview.csv and DIR/preview.png.
  /usr/bin/python3 scripts/plot_preview.py results/preview"""
import os
import sys

sys.path.insert(0, os.environ.get("RAISC_PYTHONPATH", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "python")))
from raisc import figures  # noqa: E402

d = sys.argv[1] if len(sys.argv) > 1 else "results/preview"
figures.write_preview_table(d)
figures.write_pngs(d, out_dir=d, names={"preview"})
