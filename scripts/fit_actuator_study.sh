#!/usr/bin/env bash
# Actuator identification (the study studies/actuator_fit.yaml): the bench
# test raisc design-bench proposes and the default one, made by a reference
# solution with a 10 N load cell and 20 glitches, fitted from a start a factor
# of 3 off. Writes results/actuator/bench_fit.csv (initial, fitted, standard
# error, expected standard error, true, relative error per parameter),
# bench_fit_design.yaml, bench_fit_outliers.csv, bench_fit_actuator.yaml
# (usable by --config), and the same for bench_fit_default.
#   scripts/fit_actuator_study.sh
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
"${RAISC_BUILD_DIR:-build}/raisc" run studies/actuator_fit.yaml --out results/actuator
cat results/actuator/bench_fit.csv results/actuator/bench_fit_default.csv
