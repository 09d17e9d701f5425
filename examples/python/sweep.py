#!/usr/bin/env python3
"""A sweep into a pandas table and a plot (docs/python.md).

Passive, skyhook and LQR over the sprung mass (250-400 kg) on ISO classes
A, B and C at 40 km/h: 63 closed-loop runs in one ``raisc.simulate_many``
call (the task pool and the simulator lanes), then a pandas pivot of the
RMS body acceleration and a figure of it against the sprung mass.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/sweep.py [sweep.png]
"""
import sys

import numpy as np
import pandas as pd
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

import raisc

masses = np.linspace(250.0, 400.0, 7)
cases = [(design, road, float(m)) for design in ("passive", "skyhook", "lqr") for road in "ABC" for m in masses]
configs = [raisc.Config(set={"controller.type": d, "road.class": r, "vehicle.sprung_mass": m, "simulation.duration": 10.0})
           for d, r, m in cases]
runs = raisc.simulate_many(configs)

table = pd.DataFrame([dict(controller=d, road_class=r, sprung_mass_kg=m, status=run.status, **run.metrics)
                      for (d, r, m), run in zip(cases, runs)])
print(table.pivot_table(index="sprung_mass_kg", columns=["road_class", "controller"], values="rms_body_acc_m_s2")
      .round(3).to_string())

fig, axes = plt.subplots(1, 3, figsize=(9.0, 3.0), sharex=True, constrained_layout=True)
styles = {"passive": ("k", "o", "-"), "skyhook": ("0.45", "s", "--"), "lqr": ("0.7", "^", ":")}
for ax, road in zip(axes, "ABC"):
    for design, (colour, marker, line) in styles.items():
        t = table[(table.road_class == road) & (table.controller == design)]
        ax.plot(t.sprung_mass_kg, t.rms_body_acc_m_s2, color=colour, marker=marker, linestyle=line, label=design)
    ax.set_title(f"class {road}, 40 km/h")
    ax.set_xlabel("sprung mass [kg]")
axes[0].set_ylabel("RMS body acceleration [m/s$^2$]")
axes[0].legend(frameon=False)
out = sys.argv[1] if len(sys.argv) > 1 else "sweep.png"
fig.savefig(out, dpi=120)
print(f"{len(runs)} runs, {sum(r.status != 'ok' for r in runs)} not ok; figure {out}")
