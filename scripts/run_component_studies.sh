#!/usr/bin/env bash
# Builds raisc (installing missing packages) and runs the component studies
# (each capability on its own, outside the paper study), every one a YAML
# study run by `raisc run`:
#   studies/components.yaml   -> results/components/  passive reference, Table 2 tuning, classifier
#   studies/controllers.yaml  -> results/controllers/ every design with its shipped gains vs passive
#   studies/actuator_fit.yaml -> results/actuator/    Ceres fit of a synthetic bench test
#
#   scripts/run_component_studies.sh            # full (paper budget: 20 particles x 100 iterations)
#   scripts/run_component_studies.sh --quick    # the quick profiles into results/quick/
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
raisc="${RAISC_BUILD_DIR:-build}/raisc"
if [ "${1:-}" = "--quick" ]; then
  for s in components controllers actuator_fit; do
    "$raisc" run "studies/$s.yaml" --profile quick --out "results/quick/$s"
  done
else
  "$raisc" run studies/components.yaml --out results/components
  "$raisc" run studies/controllers.yaml --out results/controllers
  "$raisc" run studies/actuator_fit.yaml --out results/actuator
fi
