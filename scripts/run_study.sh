#!/usr/bin/env bash
# Builds raisc (installing missing packages) and regenerates the main study
# into results/.
#   scripts/run_study.sh            # the full study
#   scripts/run_study.sh --quick    # a short smoke run into results/quick/
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
build="${RAISC_BUILD_DIR:-build}"
if [ "${1:-}" = "--quick" ]; then
  "$build/raisc" passive-study --out results/quick/passive --realisations 2 --duration 20
else
  "$build/raisc" passive-study --out results/passive --realisations 8 --duration 60
fi
