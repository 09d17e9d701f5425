#!/usr/bin/env bash
# Every controller with its shipped gains on ISO classes A, B, C at 40 km/h
# (10 s, 1 s settling, seeds 1-3): RMS body acceleration, % decrease against
# passive on the same road (eq 43), constraints. HOSM-NSTSM runs the paper's
# Table 2 set for the road's class. Writes results/controllers/shipped_gains.csv.
#   scripts/compare_controllers.sh
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
raisc=${RAISC_BUILD_DIR:-build}/raisc
out=results/controllers/shipped_gains.csv
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
echo "controller,gains,road,seed,rms_body_acc,passive_rms_body_acc,decrease_pct,max_abs_stroke,max_abs_force,max_tire_load_ratio,constraints_ok,status" > "$tmp"
for road in A B C; do
  for seed in 1 2 3; do
    p=$("$raisc" simulate --road "$road" --seed "$seed" | tail -1 | cut -d, -f9)
    while read -r name args; do
      row=$("$raisc" simulate --road "$road" --seed "$seed" $args | tail -1) || true
      IFS=, read -r ctl _ _ _ _ _ _ status rms _ stroke _ force _ sc _ _ _ _ ok _ <<< "$row"
      dec=$(awk -v a="$rms" -v p="$p" 'BEGIN{printf "%.1f", 100*(1-a/p)}')
      echo "$ctl,$name,$road,$seed,$rms,$p,$dec,$stroke,$force,$sc,$ok,$status" >> "$tmp"
    done <<EOF2
default --controller passive
paper_table2 --gains studies/gains/paper_table2.yaml
paper_table2_floor1e-9 --gains studies/gains/paper_table2.yaml --set controller.rate_floor=1e-9
default --controller ihosm
default --controller ann
default --controller skyhook
default --controller lqr
EOF2
  done
done
mkdir -p "$(dirname "$out")"
mv "$tmp" "$out"
trap - EXIT
column -s, -t "$out"
