#!/usr/bin/env bash
# Pareto fronts of every design (studies/pareto.yaml, docs/tuning.md "Pareto
# fronts"): RMS body acceleration against 3 x RMS S_c and against 3 x RMS
# stroke on A, B, C by NSGA-II, the H2 reference front and the passive car;
# one plot per objective pair (scripts/plot_pareto.py). Writes results/pareto/.
#   scripts/pareto_study.sh      (~2.5 min on 2 cores, after the build)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
rm -rf results/pareto
"${RAISC_BUILD_DIR:-build}/raisc" run studies/pareto.yaml --out results/pareto
RAISC_PYTHONPATH="${RAISC_BUILD_DIR:-build}/python" /usr/bin/python3 scripts/plot_pareto.py results/pareto
