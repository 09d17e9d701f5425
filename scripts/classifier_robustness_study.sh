#!/usr/bin/env bash
# The road classifier off its design point (studies/examples/classifier_robustness.yaml):
# frames right per design x speed x road class (A-E) on roads never used in
# training, for a PNN trained as the paper does, a PNN trained across designs
# and speeds, and the model-based iso_psd. Writes results/classifier_robustness/
# (robustness.csv, robustness_pnn_paper.csv, the two models and their scores)
# and a heat map beside each robustness table; prints the goals.
#   scripts/classifier_robustness_study.sh      (~40 s on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
rm -rf results/classifier_robustness
"${RAISC_BUILD_DIR:-build}/raisc" run studies/examples/classifier_robustness.yaml --out results/classifier_robustness
RAISC_PYTHONPATH="${RAISC_BUILD_DIR:-build}/python" /usr/bin/python3 scripts/plot_classifier_robustness.py results/classifier_robustness
