#!/usr/bin/env bash
# Long fuzz runs of every loader of user input (docs/hardening.md) with
# libFuzzer: a clang build in build-fuzz/ (-DRAISC_FUZZ=ON, AddressSanitizer
# and UBSan), one executable per target (tests/fuzz), each run for SECONDS
# from a corpus seeded with the shipped files. Findings (crash-*, leak-*,
# timeout-*) land in build-fuzz/fuzz/findings/TARGET/.
#   scripts/fuzz.sh [SECONDS per target, default 60] [TARGET ...]
set -euo pipefail
cd "$(dirname "$0")/.."
RAISC_EXTRA_PACKAGES="libclang-rt-dev" RAISC_BUILD_DIR=build scripts/setup.sh >/dev/null  # (and clang; the default clang's runtimes)
seconds="${1:-60}"; shift || true
targets=("$@"); [ ${#targets[@]} -eq 0 ] && targets=(config study controller_database classifier_model numeric_csv bench_csv bench_design)
build="${RAISC_FUZZ_BUILD_DIR:-build-fuzz}"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DRAISC_SANITIZE=address,undefined,fuzzer-no-link -DRAISC_FUZZ=ON >&2
cmake --build "$build" -j"$(nproc)" --target $(printf 'fuzz_%s ' "${targets[@]}") >&2
declare -A seeds=(
  [config]="results/actuator/bench_fit_actuator.yaml"
  [study]="studies/paper.yaml studies/examples/*.yaml"
  [controller_database]="studies/gains/paper_table2.yaml"
  [classifier_model]="results/paper/classifier_lambda_1.yaml results/paper/classifier_iso_psd.yaml"
  [numeric_csv]="results/paper/t4_ann_psd.csv results/paper/t4_lqr_psd.csv"
  [bench_csv]="results/actuator/bench_fit_default_bench.csv"
  [bench_design]="results/actuator/bench_fit_design.yaml")
status=0
for t in "${targets[@]}"; do
  corpus="$build/fuzz/corpus/$t"; findings="$build/fuzz/findings/$t"
  mkdir -p "$corpus" "$findings"
  for f in ${seeds[$t]}; do cp "$f" "$corpus/"; done
  echo "fuzz $t: $seconds s" >&2
  if ! "$build/fuzz/fuzz_$t" -max_total_time="$seconds" -max_len=65536 -timeout=20 -rss_limit_mb=4096 \
        -artifact_prefix="$findings/" -print_final_stats=1 "$corpus" 2> "$build/fuzz/$t.log"; then
    status=1
  fi
  grep -E "stat::number_of_executed_units|stat::new_units_added|ERROR|SUMMARY" "$build/fuzz/$t.log" | sed "s/^/  $t: /" || true
  echo "  $t: findings: $(ls "$findings" | wc -l)"
done
exit $status
