#!/usr/bin/env bash
# Builds raisc and runs the benchmarks (not tests): plant steps per second.
#   scripts/bench.sh [simulated-seconds]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
build="${RAISC_BUILD_DIR:-build}"
"$build/bench_plant" "${1:-100}"
"$build/bench_controllers" "${1:-100}"
"$build/bench_estimators" 10 21                # cost of sensors + estimators, median of 21 neighbouring pairs
"$build/bench_vector_clock"                     # why the scalar path avoids 512-bit kernels
"$build/bench_robust_evaluation" 10 10
"$build/bench_lanes" 20                        # scalar beside lanes, one group of the widest kind (issue 18)
scripts/bench_simulate_scipy.py --raisc "$build/raisc"  # raisc simulate against SciPy's solve_ivp
[ -f results/components/classifier.yaml ] && "$build/bench_classifier" results/components/classifier.yaml
