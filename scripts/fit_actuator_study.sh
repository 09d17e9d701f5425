#!/usr/bin/env bash
# Actuator identification (the study studies/actuator_fit.yaml): a synthetic
# bench test of the paper's actuator (1 % force noise), fitted from a start a
# factor of 3 off. Writes results/actuator/bench_fit.csv (initial, fitted,
# standard error, true, relative error per parameter) and
# results/actuator/bench_fit_actuator.yaml (usable by --config).
#   scripts/fit_actuator_study.sh
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
"${RAISC_BUILD_DIR:-build}/raisc" run studies/actuator_fit.yaml --out results/actuator
cat results/actuator/bench_fit.csv
