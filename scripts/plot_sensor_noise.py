#!/usr/bin/python3
"""RMS body acceleration decrease against a swept sensor figure, from the
tables of studies/examples/sensor_noise.yaml (the stroke noise) or, with
--timing, studies/examples/sensor_timing.yaml (the transport delay and the
sensors' own rate): per design and swept value the decrease against the
passive car on the same road (eq 43), mean and 95 % CI over the roads
(raisc.figures.sweep_table). Writes DIR/decrease.csv and DIR/decrease.png
(with --timing, decrease_delay.* and decrease_rate.*).
  /usr/bin/python3 scripts/plot_sensor_noise.py results/sensor_noise
  /usr/bin/python3 scripts/plot_sensor_noise.py results/sensor_timing --timing"""
import os
import sys

sys.path.insert(0, os.environ.get("RAISC_PYTHONPATH", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "python")))
from raisc import figures  # noqa: E402

args = [a for a in sys.argv[1:] if a != "--timing"]
timing = "--timing" in sys.argv
d = args[0] if args else ("results/sensor_timing" if timing else "results/sensor_noise")
names = ["decrease_delay", "decrease_rate"] if timing else ["decrease"]
for n in names:
    figures.write_sweep_table(d, n)
figures.write_pngs(d, out_dir=d, names=set(names))
