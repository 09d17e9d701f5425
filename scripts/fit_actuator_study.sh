#!/usr/bin/env bash
# Actuator identification study: a synthetic bench test (true actuator =
# the paper's defaults, 1 % force noise), fitted from a start a factor of 3
# off. Writes results/actuator/bench.csv, results/actuator_fit.csv (true,
# fitted, standard error, relative error per parameter) and
# results/actuator/actuator_fitted.yaml (usable by --config).
#   scripts/fit_actuator_study.sh
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
raisc="${RAISC_BUILD_DIR:-build}/raisc"
mkdir -p results/actuator
"$raisc" bench-data --out results/actuator/bench.csv --truth results/actuator/actuator_true.yaml \
  --noise 0.01 --bench-seed 1 --record 4
"$raisc" fit-actuator --data results/actuator/bench.csv --truth results/actuator/actuator_true.yaml \
  --initial alpha=1.3545e14,C_tp=7.383e-15,Cd_w=0.0262788 \
  --out results/actuator/actuator_fitted.yaml --report results/actuator_fit.csv
cat results/actuator_fit.csv
