#!/usr/bin/env bash
# The sweep that chose the Kalman filter's intensities (docs/sensors.md,
# "Tuning"): HOSM-NSTSM with the paper's one-road gains through the
# realistic suite and the Kalman filter, classes A-C, the suite's own
# stroke noise (5e-5 m) and the paper's 2.5e-3 and 5e-3 m, seeds 11-13 (not
# the study's roads), 10 s each. Prints, per setting, how many of the 27
# runs meet every constraint and each run's RMS body acceleration [m/s^2]
# and largest stroke [m].
#   scripts/sweep_kalman_tuning.sh [--set key=value ...]   (one setting)
#   scripts/sweep_kalman_tuning.sh --default-sweep         (the sweep of docs/sensors.md)
set -euo pipefail
cd "$(dirname "$0")/.."
raisc="${RAISC_BUILD_DIR:-build}/raisc"
gains="${RAISC_GAINS:-results/paper/tune_hosm.yaml}"

one() {
  local ok=0 total=0 line=""
  for road in A B C; do for noise in 5e-5 2.5e-3 5e-3; do for seed in 11 12 13; do
    local out
    out=$("$raisc" simulate --road "$road" --seed "$seed" --gains "$gains" --duration 10 \
          --set sensors.suite=realistic --set sensors.stroke.noise="$noise" "$@" 2>&1 | tail -1)
    total=$((total + 1))
    [ "$(echo "$out" | cut -d, -f20)" = "true" ] && ok=$((ok + 1))
    line="$line $road:$(printf %.3g "$(echo "$out" | cut -d, -f9)")/$(printf %.2g "$(echo "$out" | cut -d, -f11)")"
  done; done; done
  echo "$* | constraints met $ok/$total |$line"
}

if [ "${1:-}" = "--default-sweep" ]; then
  one
  for q in 1e2 1e3 1e5 1e6; do one --set sensors.kalman.force_intensity=$q; done
  for q in 1 10 1000; do one --set sensors.kalman.force_bias_intensity=$q; done
  for q in 1e-4 1e-3 1e-1; do one --set sensors.kalman.bias_intensity=$q; done
else
  one "$@"
fi
