#!/usr/bin/env bash
# PSO against the NLopt algorithms on the class-B HOSM-NSTSM tuning, 3 seeds
# each, 2000 evaluations each (the paper's 20 x 100), 10 s scenario.
# Writes results/tuning/optimizers.csv and optimizers_summary.csv (~7 min on 2 cores).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
"${RAISC_BUILD_DIR:-build}/raisc" compare-optimizers --controller hosm --road B --budget 2000 --seeds 3 \
  --duration 10 --out results/tuning/optimizers.csv
