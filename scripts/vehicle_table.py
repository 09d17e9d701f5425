#!/usr/bin/python3
"""The vehicle study's table (docs/vehicle.md), from its result files.

    scripts/vehicle_table.py [results/vehicle]

For each design stage of studies/vehicle.yaml and each road (A, B, C, the
A-B-C sequence): the mean RMS heave acceleration, the mean ISO 2631-1
vibration total value with its 95 % CI over the 20 roads, and how many of
the 20 runs kept every corner's constraints (the stage tables'
constraints_ok). Markdown on stdout.
"""
import csv
import os
import sys

STAGES = ["passive", "skyhook", "lqr", "car_lqr", "hosm", "hosm_half", "raisc", "raisc_no_axle_preview",
          "passive_half", "raisc_half", "raisc_half_no_axle_preview"]


def main():
    d = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "results", "vehicle")
    print("| design | road | heave [m/s^2] | vibration total value [m/s^2] | runs with every corner's constraints |")
    print("|---|---|---|---|---|")
    for st in STAGES:
        with open(os.path.join(d, st + "_summary.csv")) as f:
            summary = list(csv.DictReader(f))
        with open(os.path.join(d, st + ".csv")) as f:
            rows = list(csv.DictReader(f))
        for s in summary:
            runs = [r for r in rows if r["road_type"] == s["road_type"] and r["road_class"] == s["road_class"]]
            ok = sum(r["constraints_ok"] == "true" for r in runs)
            road = s["road_class"] if s["road_type"] == "iso" else "A-B-C"
            print(f"| {st} | {road} | {float(s['rms_body_acc_m_s2_mean']):.3f} | "
                  f"{float(s['vibration_total_value_m_s2_mean']):.3f} ± {float(s['vibration_total_value_m_s2_ci95']):.3f} | "
                  f"{ok} of {len(runs)} |")


if __name__ == "__main__":
    main()
