#!/usr/bin/env bash
# The main job: builds raisc (installing missing packages) and reruns the
# whole paper from nothing, studies/paper.yaml -> results/paper/ (tuning of
# every design, the classifier, RAISC online, Tables 2, 4, 5, Figs 6, 7-8, 9,
# 10 as CSV beside the paper's numbers), then renders the figures (PNG).
#   scripts/run_study.sh            # the full study (about 4 min on 2 cores, after the build)
#   scripts/run_study.sh --quick    # the quick profile into results/quick/paper (under a minute)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
raisc="${RAISC_BUILD_DIR:-build}/raisc"
if [ "${1:-}" = "--quick" ]; then
  out=results/quick/paper
  "$raisc" run studies/paper.yaml --profile quick --out "$out"
else
  out=results/paper
  "$raisc" run studies/paper.yaml --out "$out"
fi
# Debian's interpreter, where python3-matplotlib is installed (another python3
# may come first on PATH).
RAISC_PYTHONPATH="${RAISC_BUILD_DIR:-build}/python" /usr/bin/python3 scripts/plot_paper.py "$out"
