#!/usr/bin/env bash
# Builds raisc (installing missing packages) and regenerates the component
# studies (each capability on its own, outside the paper study) into results/:
#   results/passive/passive.csv        passive car, A, B, C, A-B-C (Table 4 passive column)
#   results/tuning/table2*.csv         PSO-tuned HOSM-NSTSM gains per class (Table 2),
#   results/tuning/hosm_db.yaml        ... as a controller database, with provenance
#   results/classifier/                the road classifier trained with those gains (Fig 6a,
#                                      Fig 6b, testing and validation F-scores, model)
#
#   scripts/run_component_studies.sh            # full (paper budget: 20 particles x 100 iterations)
#   scripts/run_component_studies.sh --quick    # a short smoke run into results/quick/
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
raisc="${RAISC_BUILD_DIR:-build}/raisc"
if [ "${1:-}" = "--quick" ]; then
  out=results/quick/components
  "$raisc" passive-study --out "$out/passive" --realisations 2 --duration 20
  "$raisc" tune --controller hosm --road A,B,C --swarm 10 --iterations 10 --duration 5 --held-out 2 \
    --out "$out/tuning/hosm_db.yaml" --log "$out/tuning/hosm_log.csv" \
    --table "$out/tuning/table2.csv" --metrics "$out/tuning/table2_metrics.csv"
  "$raisc" train-classifier --controller-db "$out/tuning/hosm_db.yaml" --train-duration 30 --test-duration 20 \
    --out "$out/classifier/classifier.yaml" --report-dir "$out/classifier"
else
  out=results
  "$raisc" passive-study --out "$out/passive" --realisations 8 --duration 60
  "$raisc" tune --controller hosm --road A,B,C --swarm 20 --iterations 100 --duration 10 --realisations 3 --held-out 5 \
    --out "$out/tuning/hosm_db.yaml" --log "$out/tuning/hosm_log.csv" \
    --table "$out/tuning/table2.csv" --metrics "$out/tuning/table2_metrics.csv"
  "$raisc" train-classifier --controller-db "$out/tuning/hosm_db.yaml" \
    --out "$out/classifier/classifier.yaml" --report-dir "$out/classifier"
fi
