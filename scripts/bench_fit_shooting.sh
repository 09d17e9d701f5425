#!/usr/bin/env bash
# Single against multiple shooting in raisc fit-actuator (docs/actuator_fit.md
# "Shooting"): a 20 s reference record with 1 % noise, fitted from starts a
# factor 3, 10 and 30 off and from a mixed start, with 1 and 10 segments.
# Prints wall time, status and each parameter's relative error, one run each.
#   scripts/bench_fit_shooting.sh [WORKDIR]
set -euo pipefail
raisc="$(cd "$(dirname "$0")/.." && pwd)/${RAISC_BUILD_DIR:-build}/raisc"
work="${1:-$(mktemp -d)}"
mkdir -p "$work" && cd "$work"
"$raisc" bench-data --out long.csv --record 20 --noise 0.01 --truth truth.yaml 2>/dev/null
run() {  # label, flags...
  local label="$1"; shift
  for seg in 1 10; do
    local t0 t1
    t0=$(date +%s.%N)
    "$raisc" fit-actuator --data long.csv --truth truth.yaml --report r.csv --out a.yaml --segments "$seg" "$@" \
      > log.txt 2>&1 || true
    t1=$(date +%s.%N)
    printf '%-28s segments %2d  %7.2f s  %s  %s\n' "$label" "$seg" "$(awk "BEGIN{print $t1 - $t0}")" \
      "$(grep -o 'status [a-z_]*' log.txt | head -1)" \
      "$(tail -n +2 r.csv | cut -d, -f1,7 | tr '\n' ' ')"
  done
}
run "factor 3" --initial-factor 3
run "factor 10" --initial-factor 10
run "factor 30" --initial-factor 30
run "alpha/30 C_tp*9 Cd_w*11" --initial alpha=1.5e12,C_tp=2e-13,Cd_w=0.1
