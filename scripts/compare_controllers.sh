#!/usr/bin/env bash
# Every controller with its shipped gains on ISO classes A, B, C (the study
# studies/controllers.yaml): results/controllers/STAGE.csv per design, each
# case with eq (43)'s decrease against passive on the same road, and
# STAGE_summary.csv (mean and 95 % CI over the road realisations).
#   scripts/compare_controllers.sh [--quick]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
raisc="${RAISC_BUILD_DIR:-build}/raisc"
if [ "${1:-}" = "--quick" ]; then
  "$raisc" run studies/controllers.yaml --profile quick --out results/quick/controllers
else
  "$raisc" run studies/controllers.yaml --out results/controllers
fi
